<?xml version="1.0" encoding="UTF-8"?>
<!-- NullFMU: pack/bench's floor for fmpy's simulate_fmu (see null.c). Not shipped. -->
<fmiModelDescription fmiVersion="2.0" modelName="NullFMU" guid="{6e0c2f3a-0000-4000-8000-000000000000}"
  description="Computes nothing: the importer's own cost of a Co-Simulation run" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="NullFMU" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="1" causality="parameter" variability="tunable"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="2" causality="parameter" variability="tunable"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="3" causality="parameter" variability="tunable"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="4" causality="output" variability="continuous"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="4"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
