<?xml version="1.0" encoding="UTF-8"?>
<!-- The shell's test model, Dahlquist's test equation with an input:
     dx/dt = lambda x + u, y = x. shell/build.rs reads this file through
     fmi2_codegen exactly as a model crate's build.rs reads its own, and the
     shell's integration tests (shell/tests/*.rs) include the generated table.
     Value references follow the order of the ScalarVariables (0-based). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Dahlquist"
  guid="{6d61a0b6-3c1e-4f0e-9a43-2b7f5d1c0e11}"
  description="Dahlquist's test equation dx/dt = lambda x + u with output y = x: the fmi2_shell's test model"
  author="USMContact developers"
  version="0.1.0"
  generationTool="fmi2_shell shell/build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="Dahlquist"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="Dahlquist"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, mode changes, resets"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, and tolerated misuse"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logExplicitStability" description="Model Exchange: one message (status fmi2Warning in the logger; every call still returns fmi2OK) when the importer's steps are forward Euler steps above the explicit stability limit the FMU computes from its Jacobian (h &lt; min -2 Re(lambda)/|lambda|^2 over its eigenvalues lambda) and the states diverge: the results are then wrong; on with loggingOn, or by name in fmi2SetDebugLogging"/>
    <Category name="logAll" description="Everything, including every call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time t">
      <Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="lambda" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="lambda: the eigenvalue of dx/dt = lambda x + u">
      <Real unit="1/s" min="-1000" max="100" start="-1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="u" valueReference="2" causality="input" variability="continuous" description="u: the input added to dx/dt">
      <Real min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x" valueReference="3" causality="local" variability="continuous" initial="exact" description="x: the state">
      <Real start="1"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="der(x)" valueReference="4" causality="local" variability="continuous" initial="calculated" description="dx/dt = lambda x + u">
      <Real unit="1/s" derivative="4"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="y" valueReference="5" causality="output" variability="continuous" initial="calculated" description="y = x">
      <Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <!-- dependenciesKind: y = x (factor 1: constant); dx/dt = lambda x + u
         (u with factor 1: constant; x with the fixed parameter lambda: fixed) -->
    <Outputs>
      <Unknown index="6" dependencies="4" dependenciesKind="constant"/>
    </Outputs>
    <Derivatives>
      <Unknown index="5" dependencies="3 4" dependenciesKind="constant fixed"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5" dependencies="2 3 4"/>
      <Unknown index="6" dependencies="4" dependenciesKind="constant"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
