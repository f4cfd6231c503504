<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth for USMStator's variables: stator/build.rs
     reads this file through fmi2_codegen and generates the value references,
     the variable table and the GUID check; a variable here without code (or
     code without a variable) fails the build. Value references follow the
     order of the ScalarVariables (0-based). The state vector is the union of
     both formulations' states: theta, the instantaneous inst_* and the
     envelope env_*; the formulation not selected keeps its states at their
     start values with zero derivatives. ModelStructure dependencies are the
     union over both formulations. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="USMStator"
  guid="{47371835-171b-4114-a3a0-88cee991f54a}"
  description="Piezoelectric stator (two orthogonal bending modes, force factor, clamped capacitance, dielectric loss) of a rotary travelling-wave ultrasonic motor with its two-phase series-L resonant inverter; instantaneous or envelope formulation; companion of USMContact. Model Exchange with forward Euler is stable only for steps below 2.5e-8 s (instantaneous formulation) or 5.2e-6 s (envelope), h &lt; min -2 Re(lambda)/|lambda|^2 over the eigenvalues of the Jacobian at the start values; above, the FMU logs one warning in the category logExplicitStability once the states diverge."
  author="USMContact developers"
  version="0.1.0"
  generationTool="USMStator stator/build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="USMStator"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="USMStator"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/>
      <DisplayUnit name="kHz" factor="1e-3"/>
    </Unit>
    <Unit name="rad"><BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1e6"/>
    </Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1e3"/>
    </Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="1e-3"/>
    </Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/V"><BaseUnit s="1" A="1" m="-1"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="A/s"><BaseUnit A="1" s="-1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="V/m"><BaseUnit kg="1" m="1" s="-3" A="-1"/></Unit>
    <Unit name="V/s"><BaseUnit kg="1" m="2" s="-4" A="-1"/></Unit>
    <Unit name="C"><BaseUnit s="1" A="1"/>
      <DisplayUnit name="uC" factor="1e6"/>
    </Unit>
    <Unit name="F"><BaseUnit kg="-1" m="-2" s="4" A="2"/>
      <DisplayUnit name="nF" factor="1e9"/>
    </Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/>
      <DisplayUnit name="mH" factor="1e3"/>
    </Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="mJ" factor="1e3"/>
    </Unit>
  </UnitDefinitions>

  <!-- The items of the selectors as structured data: each Enumeration type is
       named after the Integer parameter it enumerates (the parameter stays an
       Integer here, with min/max the items' range: libcosim drops FMI 2.0
       Enumeration variables, docs/importers.md). The FMI 3.0 description
       (pack/fmi3xml.py) makes these parameters Enumerations of these types. -->
  <TypeDefinitions>
    <SimpleType name="formulation" description="Formulation of the stator">
      <Enumeration>
        <Item name="instantaneous" value="1" description="every carrier period resolved, states inst_*, couples to USMContact with excitation = 2 through w1, w2, w1_dot, w2_dot and F_d1, F_d2"/>
        <Item name="envelope" value="2" description="carrier-free phasors relative to the carrier phase theta, states env_*, couples to USMContact's period-averaged mode through w1_hat, w2_hat, phi_m and F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="waveform" description="Inverter output waveform">
      <Enumeration>
        <Item name="square" value="1" description="half-bridge +-V_dc/2, + for theta_p mod 2 pi in [0, pi) (Model Exchange: its switching instants are time events)"/>
        <Item name="fundamental" value="2" description="(4/pi)(V_dc/2) sin(theta_p) only"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Initialisation, mode changes, resets"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logExplicitStability" description="Model Exchange: one message (status fmi2Warning in the logger; every call still returns fmi2OK) when the importer's steps are forward Euler steps above the explicit stability limit the FMU computes from its Jacobian (h &lt; min -2 Re(lambda)/|lambda|^2 over its eigenvalues lambda) and the states diverge: the results are then wrong; on with loggingOn, or by name in fmi2SetDebugLogging"/>
    <Category name="logAll" description="Everything, including every call"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="0.02" tolerance="1e-6" stepSize="2e-6"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time t">
      <Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="formulation" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Formulation, one of two items (any other value is refused with fmi2Error): 1 = instantaneous: every carrier period resolved, states inst_*, couples to USMContact with excitation = 2 through w1, w2, w1_dot, w2_dot and F_d1, F_d2; 2 = envelope: carrier-free phasors relative to the carrier phase theta, states env_*, couples to USMContact's period-averaged mode through w1_hat, w2_hat, phi_m and F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="waveform" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Inverter output waveform, one of two items (any other value is refused with fmi2Error): 1 = square: half-bridge +-V_dc/2, + for theta_p mod 2 pi in [0, pi) (Model Exchange: its switching instants are time events); 2 = fundamental: (4/pi)(V_dc/2) sin(theta_p) only. The envelope formulation always takes the fundamental (4/pi)(V_dc/2), so both items give the same envelope">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="m1" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="m1: modal mass of mode 1 (sine mode, driven by phase 1), modal coordinate = vertical displacement of the contact surface (half the vibrating ring mass); assumed, derived in docs/stator.md (default: both modes alike)">
      <Real unit="kg" min="1e-4" max="10" start="0.05933854183488753"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="k1" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="k1: modal stiffness of mode 1 (sine mode, driven by phase 1), electrodes shorted, f_m = sqrt(k1/m1)/(2 pi) = 43 223 Hz, times (1 + k_drift); assumed, derived in docs/stator.md (default: both modes alike)">
      <Real unit="N/m" displayUnit="N/mm" min="1e6" max="1e13" start="4376498141.437979"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="d1" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="d1: modal damping of mode 1 (sine mode, driven by phase 1), Q_m = sqrt(k1 m1)/d1 = 300 unloaded; assumed (default: both modes alike)">
      <Real unit="N.s/m" min="0" max="1e5" start="53.71685211013859"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="alpha1" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="alpha1: force factor of phase 1's ceramic: force alpha1 u1 on mode 1, motional current alpha1 w1_dot; assumed, derived from d31, s11 and the section (default: both phases alike)">
      <Real unit="N/V" min="0" max="10" start="0.7788897936270274"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="C_p1" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="C_p1: clamped capacitance of phase 1's ceramic, C_p1 du_C1/dt = i1 - alpha1 w1_dot; assumed (default: both phases alike)">
      <Real unit="F" displayUnit="nF" min="1e-10" max="1e-5" start="1.8711213452455744e-08"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="R_s1" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="R_s1: dielectric loss of phase 1's ceramic as a resistance in series with C_p1, tan(delta)/(omega_nom C_p1), tan(delta) = 0.004 at 45 kHz; u1 = u_C1 + R_s1 (i1 - alpha1 w1_dot); assumed (default: both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="0.7560763543508284"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="L1" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="L1: series inductance of phase 1's resonant circuit, resonating with C_p1 at 45 kHz; L1 di1/dt = v_s1 - R_L1 i1 - u1; assumed (default: both phases alike)">
      <Real unit="H" displayUnit="mH" min="1e-6" max="1" start="0.0006685182730546322"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="R_L1" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="R_L1: resistance of phase 1's series coil, coil Q = 100 at 45 kHz; assumed (default: both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="1.890190885877071"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="m2" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="m2: modal mass of mode 2 (cosine mode, driven by phase 2), modal coordinate = vertical displacement of the contact surface (half the vibrating ring mass); assumed, derived in docs/stator.md (default: both modes alike)">
      <Real unit="kg" min="1e-4" max="10" start="0.05933854183488753"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="k2" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="k2: modal stiffness of mode 2 (cosine mode, driven by phase 2), electrodes shorted, f_m = sqrt(k2/m2)/(2 pi) = 43 223 Hz, times (1 + k_drift); assumed, derived in docs/stator.md (default: both modes alike)">
      <Real unit="N/m" displayUnit="N/mm" min="1e6" max="1e13" start="4376498141.437979"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="d2" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="d2: modal damping of mode 2 (cosine mode, driven by phase 2), Q_m = sqrt(k2 m2)/d2 = 300 unloaded; assumed (default: both modes alike)">
      <Real unit="N.s/m" min="0" max="1e5" start="53.71685211013859"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="alpha2" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="alpha2: force factor of phase 2's ceramic: force alpha2 u2 on mode 2, motional current alpha2 w2_dot; assumed, derived from d31, s11 and the section (default: both phases alike)">
      <Real unit="N/V" min="0" max="10" start="0.7788897936270274"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="C_p2" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="C_p2: clamped capacitance of phase 2's ceramic, C_p2 du_C2/dt = i2 - alpha2 w2_dot; assumed (default: both phases alike)">
      <Real unit="F" displayUnit="nF" min="1e-10" max="1e-5" start="1.8711213452455744e-08"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="R_s2" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="R_s2: dielectric loss of phase 2's ceramic as a resistance in series with C_p2, tan(delta)/(omega_nom C_p2), tan(delta) = 0.004 at 45 kHz; u2 = u_C2 + R_s2 (i2 - alpha2 w2_dot); assumed (default: both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="0.7560763543508284"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="L2" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="L2: series inductance of phase 2's resonant circuit, resonating with C_p2 at 45 kHz; L2 di2/dt = v_s2 - R_L2 i2 - u2; assumed (default: both phases alike)">
      <Real unit="H" displayUnit="mH" min="1e-6" max="1" start="0.0006685182730546322"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="R_L2" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="R_L2: resistance of phase 2's series coil, coil Q = 100 at 45 kHz; assumed (default: both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="1.890190885877071"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="sensor_gain" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="sensor_gain: u_sensor = sensor_gain w1, the open-circuit voltage of a sensor electrode on an antinode of mode 1 per metre of its displacement; default alpha1/C_p1 at the defaults (a lambda/2 segment of the same ceramic, poled for a positive sign: its force factor and its capacitance both scale with its area, so the ratio is that of the phase electrodes; 41.6 V at w1 = 1 um)">
      <Real unit="V/m" min="0" max="1e10" start="41626899.05741"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="f_s" valueReference="20" causality="input" variability="continuous" description="f_s: switching frequency of the inverter, dtheta/dt = 2 pi f_s (theta continuous when f_s changes); envelope coupling: keep USMContact's f_s parameter equal">
      <Real unit="Hz" displayUnit="kHz" min="1000" max="1000000" start="45000"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="V_dc" valueReference="21" causality="input" variability="continuous" description="V_dc: DC-link voltage of the half bridges: square wave +-V_dc/2, fundamental amplitude (4/pi)(V_dc/2); start 65.3 V gives w_hat = 0.98 um at the rated contact load">
      <Real unit="V" min="0" max="10000" start="65.3"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="phase_shift" valueReference="22" causality="input" variability="continuous" description="Delta: phase shift of phase 2's carrier ahead of phase 1's, theta_2 = theta + Delta; phi_m is close to Delta near resonance (+90 deg: USMContact's ideal wave, rotor turns negative)">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="k_drift" valueReference="23" causality="input" variability="continuous" description="k_drift: relative drift of the modal stiffness of both modes, k_i (1 + k_drift) (the resonance moving with temperature or wear, for frequency tracking: f_m moves by about k_drift/2); range +-0.2, +-10 % in f_m, beyond any drift of a working stator; at held states a change moves E by the potential energy, booked in E_retune">
      <Real unit="1" min="-0.2" max="0.2" start="0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="V_ratio2" valueReference="24" causality="input" variability="continuous" description="V_ratio2: amplitude of phase 2's inverter relative to phase 1's: phase 2's half bridge on its own DC link V_ratio2 V_dc (square wave +-V_ratio2 V_dc/2, fundamental (4/pi) V_ratio2 V_dc/2), for wave-symmetry control; 0 switches phase 2 off (a standing wave), 2 is twice phase 1's voltage, more than any correction for modes a few percent apart">
      <Real unit="1" min="0" max="2" start="1"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="F_d1" valueReference="25" causality="input" variability="continuous" description="F_d1: instantaneous modal force of the contact on mode 1, m1 w1_ddot + d1 w1_dot + k1 (1 + k_drift) w1 = alpha1 u1 + F_d1 (from USMContact with excitation = 2; formulation = 1)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="F_d2" valueReference="26" causality="input" variability="continuous" description="F_d2: instantaneous modal force of the contact on mode 2, m2 w2_ddot + d2 w2_dot + k2 (1 + k_drift) w2 = alpha2 u2 + F_d2 (from USMContact with excitation = 2; formulation = 1)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="F_d1_sin" valueReference="27" causality="input" variability="continuous" description="F_d1_sin: fundamental coefficient of the contact's modal force on mode 1, F_d1 = F_d1_sin sin(theta_1) + F_d1_cos cos(theta_1), theta_1 the mode's own phase; in phase with the displacement (a stiffness: -k_c w_hat for a spring) (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="F_d1_cos" valueReference="28" causality="input" variability="continuous" description="F_d1_cos: fundamental coefficient of the contact's modal force on mode 1, F_d1 = F_d1_sin sin(theta_1) + F_d1_cos cos(theta_1), theta_1 the mode's own phase; in phase with the velocity (a damping: -d_c omega w_hat); mean power into the contact -omega w_hat F_cos/2 (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="F_d2_sin" valueReference="29" causality="input" variability="continuous" description="F_d2_sin: fundamental coefficient of the contact's modal force on mode 2, F_d2 = F_d2_sin sin(theta_2) + F_d2_cos cos(theta_2), theta_2 the mode's own phase; in phase with the displacement (a stiffness: -k_c w_hat for a spring) (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="F_d2_cos" valueReference="30" causality="input" variability="continuous" description="F_d2_cos: fundamental coefficient of the contact's modal force on mode 2, F_d2 = F_d2_sin sin(theta_2) + F_d2_cos cos(theta_2), theta_2 the mode's own phase; in phase with the velocity (a damping: -d_c omega w_hat); mean power into the contact -omega w_hat F_cos/2 (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="theta" valueReference="31" causality="local" variability="continuous" initial="exact" description="theta: carrier phase of phase 1, dtheta/dt = 2 pi f_s; phase 2 switches on theta + Delta (both formulations); a state">
      <Real unit="rad" nominal="1" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="der(theta)" valueReference="32" causality="local" variability="continuous" description="dtheta/dt: 2 pi f_s">
      <Real unit="rad/s" derivative="32"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="inst_i1" valueReference="33" causality="local" variability="continuous" initial="exact" description="i1: current through the series coil of phase 1 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="der(inst_i1)" valueReference="34" causality="local" variability="continuous" description="dinst_i1/dt: L1 di1/dt = v_s1 - R_L1 i1 - u1">
      <Real unit="A/s" derivative="34"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="inst_uC1" valueReference="35" causality="local" variability="continuous" initial="exact" description="u_C1: voltage on the clamped capacitance of phase 1 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="der(inst_uC1)" valueReference="36" causality="local" variability="continuous" description="dinst_uC1/dt: C_p1 du_C1/dt = i1 - alpha1 w1_dot">
      <Real unit="V/s" derivative="36"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="inst_w1" valueReference="37" causality="local" variability="continuous" initial="exact" description="w1: modal displacement of mode 1 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="der(inst_w1)" valueReference="38" causality="local" variability="continuous" description="dinst_w1/dt: dw1/dt = w1_dot">
      <Real unit="m/s" derivative="38"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="inst_w1_dot" valueReference="39" causality="local" variability="continuous" initial="exact" description="w1_dot: modal velocity of mode 1 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="der(inst_w1_dot)" valueReference="40" causality="local" variability="continuous" description="dinst_w1_dot/dt: m1 dw1_dot/dt = alpha1 u1 - k1 (1 + k_drift) w1 - d1 w1_dot + F_d1">
      <Real unit="m/s2" derivative="40"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="inst_i2" valueReference="41" causality="local" variability="continuous" initial="exact" description="i2: current through the series coil of phase 2 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="der(inst_i2)" valueReference="42" causality="local" variability="continuous" description="dinst_i2/dt: L2 di2/dt = v_s2 - R_L2 i2 - u2">
      <Real unit="A/s" derivative="42"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="inst_uC2" valueReference="43" causality="local" variability="continuous" initial="exact" description="u_C2: voltage on the clamped capacitance of phase 2 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="der(inst_uC2)" valueReference="44" causality="local" variability="continuous" description="dinst_uC2/dt: C_p2 du_C2/dt = i2 - alpha2 w2_dot">
      <Real unit="V/s" derivative="44"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="inst_w2" valueReference="45" causality="local" variability="continuous" initial="exact" description="w2: modal displacement of mode 2 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="der(inst_w2)" valueReference="46" causality="local" variability="continuous" description="dinst_w2/dt: dw2/dt = w2_dot">
      <Real unit="m/s" derivative="46"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="inst_w2_dot" valueReference="47" causality="local" variability="continuous" initial="exact" description="w2_dot: modal velocity of mode 2 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="der(inst_w2_dot)" valueReference="48" causality="local" variability="continuous" description="dinst_w2_dot/dt: m2 dw2_dot/dt = alpha2 u2 - k2 (1 + k_drift) w2 - d2 w2_dot + F_d2">
      <Real unit="m/s2" derivative="48"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="env_q1_s" valueReference="49" causality="local" variability="continuous" initial="exact" description="Q1_s: sin component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="der(env_q1_s)" valueReference="50" causality="local" variability="continuous" description="denv_q1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="50"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="env_q1_c" valueReference="51" causality="local" variability="continuous" initial="exact" description="Q1_c: cos component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="der(env_q1_c)" valueReference="52" causality="local" variability="continuous" description="denv_q1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="52"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="env_w1_s" valueReference="53" causality="local" variability="continuous" initial="exact" description="W1_s: sin component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="der(env_w1_s)" valueReference="54" causality="local" variability="continuous" description="denv_w1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="54"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="env_w1_c" valueReference="55" causality="local" variability="continuous" initial="exact" description="W1_c: cos component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="der(env_w1_c)" valueReference="56" causality="local" variability="continuous" description="denv_w1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="56"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="env_q2_s" valueReference="57" causality="local" variability="continuous" initial="exact" description="Q2_s: sin component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="der(env_q2_s)" valueReference="58" causality="local" variability="continuous" description="denv_q2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="58"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="env_q2_c" valueReference="59" causality="local" variability="continuous" initial="exact" description="Q2_c: cos component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="der(env_q2_c)" valueReference="60" causality="local" variability="continuous" description="denv_q2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="60"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="env_w2_s" valueReference="61" causality="local" variability="continuous" initial="exact" description="W2_s: sin component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="der(env_w2_s)" valueReference="62" causality="local" variability="continuous" description="denv_w2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="62"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="env_w2_c" valueReference="63" causality="local" variability="continuous" initial="exact" description="W2_c: cos component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="der(env_w2_c)" valueReference="64" causality="local" variability="continuous" description="denv_w2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="64"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="w1" valueReference="65" causality="output" variability="continuous" description="w1: modal displacement of mode 1 (sine mode) for USMContact's input w1 (excitation = 2); envelope: Im{W1 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="w2" valueReference="66" causality="output" variability="continuous" description="w2: modal displacement of mode 2 (cosine mode) for USMContact's input w2; envelope: Im{W2 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="w1_dot" valueReference="67" causality="output" variability="continuous" description="w1_dot: modal velocity of mode 1 for USMContact's input w1_dot; envelope: Im{(j omega W1 + dW1/dt) exp(j theta)}">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="w2_dot" valueReference="68" causality="output" variability="continuous" description="w2_dot: modal velocity of mode 2 for USMContact's input w2_dot">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="w1_hat" valueReference="69" causality="output" variability="continuous" description="w1_hat = |W1|: amplitude of mode 1 for USMContact's input w1_hat (period-averaged mode); instantaneous: quadrature estimate sqrt(w1^2 + (w1_dot/omega)^2), exact for a pure sinusoid">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="w2_hat" valueReference="70" causality="output" variability="continuous" description="w2_hat = |W2|: amplitude of mode 2 for USMContact's input w2_hat">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="phi_m" valueReference="71" causality="output" variability="continuous" description="phi_m = arg W2 - arg W1 in (-pi, pi]: temporal phase of mode 2 against mode 1, for USMContact's input phi_m; instantaneous: from the quadrature estimates">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="i1" valueReference="72" causality="output" variability="continuous" description="i1: inverter (coil) current of phase 1; envelope: Im{I1 exp(j theta)}">
      <Real unit="A"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="i2" valueReference="73" causality="output" variability="continuous" description="i2: inverter (coil) current of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="v_s1" valueReference="74" causality="output" variability="continuous" description="v_s1: inverter output voltage of phase 1 (square wave or fundamental; envelope: the fundamental)">
      <Real unit="V"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="v_s2" valueReference="75" causality="output" variability="continuous" description="v_s2: inverter output voltage of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="u1" valueReference="76" causality="output" variability="continuous" description="u1 = u_C1 + R_s1 (i1 - alpha1 w1_dot): terminal voltage of phase 1's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="u2" valueReference="77" causality="output" variability="continuous" description="u2: terminal voltage of phase 2's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="i1_hat" valueReference="78" causality="output" variability="continuous" description="i1_hat = |I1|: current amplitude of phase 1 (fundamental); instantaneous: quadrature estimate sqrt(i1^2 + (di1/dt/omega)^2)">
      <Real unit="A"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="i2_hat" valueReference="79" causality="output" variability="continuous" description="i2_hat = |I2|: current amplitude of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="u1_hat" valueReference="80" causality="output" variability="continuous" description="u1_hat = |U1|: terminal-voltage amplitude of phase 1 (fundamental); instantaneous: quadrature estimate">
      <Real unit="V"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="u2_hat" valueReference="81" causality="output" variability="continuous" description="u2_hat = |U2|: terminal-voltage amplitude of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="P_in" valueReference="82" causality="output" variability="continuous" description="P_in = v_s1 i1 + v_s2 i2: electrical input power from the DC link (instantaneous; envelope: carrier-period mean (1/2) Re{V I*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="P_copper" valueReference="83" causality="output" variability="continuous" description="P_copper = R_L1 i1^2 + R_L2 i2^2: coil losses (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="P_dielectric" valueReference="84" causality="output" variability="continuous" description="P_dielectric = R_s1 (i1 - alpha1 w1_dot)^2 + R_s2 (i2 - alpha2 w2_dot)^2: dielectric losses of the ceramics (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="P_damping" valueReference="85" causality="output" variability="continuous" description="P_damping = d1 w1_dot^2 + d2 w2_dot^2: mechanical losses of the modes (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="P_contact" valueReference="86" causality="output" variability="continuous" description="P_contact = -(F_d1 w1_dot + F_d2 w2_dot): power the stator gives to the contact, USMContact's p_n + p_t (envelope: mean -(1/2) Re{F V*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="P_loss" valueReference="87" causality="local" variability="continuous" description="P_loss = P_copper + P_dielectric + P_damping: all losses of stator and inverter">
      <Real unit="W"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="E" valueReference="88" causality="local" variability="continuous" description="E: stored energy of both phases, (1/2)(L i^2 + C_p u_C^2 + m w_dot^2 + k (1 + k_drift) w^2) summed with each phase's values; envelope: (1/4)(|Q - alpha W|^2/C_p + k|W|^2 + omega^2 (L|Q|^2 + m|W|^2)), the carrier-period mean in steady state and the energy the envelope equation conserves (P_in = P_loss + P_contact + dE/dt exactly)">
      <Real unit="J" displayUnit="mJ"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="dE_dt" valueReference="89" causality="local" variability="continuous" description="dE/dt: instantaneous: computed from the state derivatives, so P_in = P_loss + P_contact + dE_dt checks the energy chain; envelope: P_in - P_loss - P_contact, the time derivative of the envelope's E at held inputs">
      <Real unit="W"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="E_in" valueReference="90" causality="output" variability="continuous" initial="exact" description="E_in = integral of P_in dt since initialisation: electrical input energy. Co-Simulation: integrated in each doStep along the exact propagation (Van Loan's block exponential, to rounding); Model Exchange: not integrated, stays at 0 (integrate P_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="E_copper" valueReference="91" causality="output" variability="continuous" initial="exact" description="E_copper = integral of P_copper dt: coil losses since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="E_dielectric" valueReference="92" causality="output" variability="continuous" initial="exact" description="E_dielectric = integral of P_dielectric dt: dielectric losses since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="E_damping" valueReference="93" causality="output" variability="continuous" initial="exact" description="E_damping = integral of P_damping dt: mechanical losses of the modes since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="E_contact" valueReference="94" causality="output" variability="continuous" initial="exact" description="E_contact = integral of P_contact dt: work delivered to the contact since initialisation, with the modal forces as the stator holds them over each step (integrated as E_in); E_in + E_retune = E_copper + E_dielectric + E_damping + E_contact + E - E(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="E_contact_envelope" valueReference="95" causality="output" variability="continuous" initial="exact" description="Envelope: the part of E_contact done along the envelope's own rate, integral of -(1/2) Re{F W_dot*} dt (the in-phase force working along dw_hat/dt: taken up and returned by the contact layer, not in USMContact's period-averaged p_n + p_t at held w_hat); E_contact - E_contact_envelope is the mean power -(1/2) Re{F (j omega W)*} the contact books. 0 in the instantaneous formulation. Co-Simulation only, as E_in">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="E_retune" valueReference="96" causality="output" variability="continuous" initial="exact" description="The sum of the jumps of E at communication points where f_s (envelope: E's kinetic part (1/4) omega^2 (L|Q|^2 + m|W|^2) follows omega at the same phasors) or k_drift (both formulations: the potential energy follows the stiffness at the same displacement) was changed; E_in + E_retune = E_copper + E_dielectric + E_damping + E_contact + E - E(0). 0 in the instantaneous formulation at a constant k_drift. Co-Simulation only">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="P_contact_envelope" valueReference="97" causality="output" variability="continuous" description="Envelope: the part of P_contact along the envelope's own rate, -(1/2) Re{F W_dot*} (W_dot = dW/dt, 0 in steady state); P_contact - P_contact_envelope = -(1/2) Re{F (j omega W)*} is USMContact's period-averaged p_n + p_t at the same w_hat. 0 in the instantaneous formulation">
      <Real unit="W"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="u_sensor" valueReference="98" causality="output" variability="continuous" description="u_sensor = sensor_gain w1: the sensor electrode's voltage (instantaneous; envelope: sensor_gain Im{W1 exp(j theta)})">
      <Real unit="V"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="u_sensor_hat" valueReference="99" causality="output" variability="continuous" description="u_sensor_hat = sensor_gain w1_hat: the sensor voltage's amplitude (envelope: sensor_gain |W1|; instantaneous: from the quadrature estimate of w1_hat)">
      <Real unit="V"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="phi_i1" valueReference="100" causality="output" variability="continuous" description="phi_i1 = arg I1 - arg U1 in (-pi, pi]: phase of phase 1's current against its terminal voltage u1 (positive: the current leads, capacitive), for frequency tracking; envelope: from the phasors; instantaneous: from the quadrature estimates of i1 and u1 (their fundamental for a sinusoid, the square wave's harmonics ripple in it); 0 at zero current">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="phi_i2" valueReference="101" causality="output" variability="continuous" description="phi_i2 = arg I2 - arg U2 in (-pi, pi]: phase of phase 2's current against its terminal voltage u2, as phi_i1">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="66" dependencies="32 38 54 56"/>
      <Unknown index="67" dependencies="32 46 62 64"/>
      <Unknown index="68" dependencies="21 22 24 28 29 32 40 50 52 54 56"/>
      <Unknown index="69" dependencies="21 22 23 24 25 30 31 32 48 58 60 62 64"/>
      <Unknown index="70" dependencies="21 38 40 54 56"/>
      <Unknown index="71" dependencies="21 46 48 62 64"/>
      <Unknown index="72" dependencies="21 38 40 46 48 54 56 62 64"/>
      <Unknown index="73" dependencies="21 22 24 28 29 32 34 50 52 54 56"/>
      <Unknown index="74" dependencies="21 22 23 24 25 30 31 32 42 58 60 62 64"/>
      <Unknown index="75" dependencies="22 32"/>
      <Unknown index="76" dependencies="22 23 25 32"/>
      <Unknown index="77" dependencies="21 22 24 28 29 32 34 36 40 50 52 54 56"/>
      <Unknown index="78" dependencies="21 22 23 24 25 30 31 32 42 44 48 58 60 62 64"/>
      <Unknown index="79" dependencies="21 22 24 28 29 32 34 36 40 50 52 54 56"/>
      <Unknown index="80" dependencies="21 22 23 24 25 30 31 32 42 44 48 58 60 62 64"/>
      <Unknown index="81" dependencies="21 22 24 26 28 29 32 34 36 38 40 50 52 54 56"/>
      <Unknown index="82" dependencies="21 22 23 24 25 27 30 31 32 42 44 46 48 58 60 62 64"/>
      <Unknown index="83" dependencies="21 22 23 24 25 28 29 30 31 32 34 42 50 52 54 56 58 60 62 64"/>
      <Unknown index="84" dependencies="21 22 23 24 25 28 29 30 31 32 34 42 50 52 54 56 58 60 62 64"/>
      <Unknown index="85" dependencies="21 22 23 24 25 28 29 30 31 32 34 40 42 48 50 52 54 56 58 60 62 64"/>
      <Unknown index="86" dependencies="21 22 23 24 25 28 29 30 31 32 40 48 50 52 54 56 58 60 62 64"/>
      <Unknown index="87" dependencies="21 22 23 24 25 26 27 28 29 30 31 32 40 48 50 52 54 56 58 60 62 64"/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies="21 22 23 24 25 26 27 28 29 30 31 32 40 48 50 52 54 56 58 60 62 64"/>
      <Unknown index="99" dependencies="32 38 54 56"/>
      <Unknown index="100" dependencies="21 38 40 54 56"/>
      <Unknown index="101" dependencies="21 22 24 26 28 29 32 34 36 38 40 50 52 54 56"/>
      <Unknown index="102" dependencies="21 22 23 24 25 27 30 31 32 42 44 46 48 58 60 62 64"/>
    </Outputs>
    <!-- dependenciesKind where the equations are linear in a known (the instantaneous
         formulation's phases, stator/physics instantaneous.rs phase_rhs: L di/dt =
         v_s - R_L i - u, C_p du_C/dt = i - alpha w_dot, dw/dt = w_dot, m dw_dot/dt =
         alpha u - k w - d w_dot + F_d, u = u_C + R_s (i - alpha w_dot)): the factors are
         fixed parameters (zero in the envelope formulation, where these states are held:
         fixed too, the formulation being a fixed parameter); dtheta/dt = 2 pi f_s: the
         constant factor 2 pi. The source voltage is nonlinear in theta (square wave or
         sine), so V_dc, theta and phase_shift stay "dependent"; so does every known of
         the envelope formulation, whose factors depend on omega = 2 pi f_s, an input. The input
         k_drift scales the modal stiffness, k_i (1 + k_drift): the factor of w_i in
         dw_i_dot/dt depends on it, so that w_i and k_drift are "dependent" there. -->
    <Derivatives>
      <Unknown index="33" dependencies="21" dependenciesKind="constant"/>
      <Unknown index="35" dependencies="22 32 34 36 40" dependenciesKind="dependent dependent fixed fixed fixed"/>
      <Unknown index="37" dependencies="34 40" dependenciesKind="fixed fixed"/>
      <Unknown index="39" dependencies="40" dependenciesKind="fixed"/>
      <Unknown index="41" dependencies="24 26 34 36 38 40" dependenciesKind="dependent fixed fixed fixed dependent fixed"/>
      <Unknown index="43" dependencies="22 23 25 32 42 44 48" dependenciesKind="dependent dependent dependent dependent fixed fixed fixed"/>
      <Unknown index="45" dependencies="42 48" dependenciesKind="fixed fixed"/>
      <Unknown index="47" dependencies="48" dependenciesKind="fixed"/>
      <Unknown index="49" dependencies="24 27 42 44 46 48" dependenciesKind="dependent fixed fixed fixed dependent fixed"/>
      <Unknown index="51" dependencies="21 22 24 28 29 50 52 54 56"/>
      <Unknown index="53" dependencies="21 22 24 28 29 50 52 54 56"/>
      <Unknown index="55" dependencies="21 22 24 28 29 50 52 54 56"/>
      <Unknown index="57" dependencies="21 22 24 28 29 50 52 54 56"/>
      <Unknown index="59" dependencies="21 22 23 24 25 30 31 58 60 62 64"/>
      <Unknown index="61" dependencies="21 22 23 24 25 30 31 58 60 62 64"/>
      <Unknown index="63" dependencies="21 22 23 24 25 30 31 58 60 62 64"/>
      <Unknown index="65" dependencies="21 22 23 24 25 30 31 58 60 62 64"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="33"/>
      <Unknown index="35"/>
      <Unknown index="37"/>
      <Unknown index="39"/>
      <Unknown index="41"/>
      <Unknown index="43"/>
      <Unknown index="45"/>
      <Unknown index="47"/>
      <Unknown index="49"/>
      <Unknown index="51"/>
      <Unknown index="53"/>
      <Unknown index="55"/>
      <Unknown index="57"/>
      <Unknown index="59"/>
      <Unknown index="61"/>
      <Unknown index="63"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
