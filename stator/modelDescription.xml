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
    providesDirectionalDerivative="false"/>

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
    providesDirectionalDerivative="false"/>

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
    <!-- 4 --><ScalarVariable name="m" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="m: modal mass of each bending mode, modal coordinate = vertical displacement of the contact surface (half the vibrating ring mass); assumed, derived in docs/stator.md (both phases alike)">
      <Real unit="kg" min="1e-4" max="10" start="0.05933854183488753"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="k" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="k: modal stiffness of each mode, electrodes shorted, f_m = sqrt(k/m)/(2 pi) = 43 223 Hz; assumed, derived in docs/stator.md (both phases alike)">
      <Real unit="N/m" displayUnit="N/mm" min="1e6" max="1e13" start="4376498141.437979"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="d" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="d: modal damping of each mode, Q_m = sqrt(k m)/d = 300 unloaded; assumed (both phases alike)">
      <Real unit="N.s/m" min="0" max="1e5" start="53.71685211013859"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="alpha" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="alpha: force factor of each phase's ceramic: force alpha u on the mode, motional current alpha w_dot; assumed, derived from d31, s11 and the section (both phases alike)">
      <Real unit="N/V" min="0" max="10" start="0.7788897936270274"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="C_p" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="C_p: clamped capacitance of each phase's ceramic, C_p du_C/dt = i - alpha w_dot; assumed (both phases alike)">
      <Real unit="F" displayUnit="nF" min="1e-10" max="1e-5" start="1.8711213452455744e-08"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="R_s" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="R_s: dielectric loss of the ceramic as a resistance in series with C_p, tan(delta)/(omega_nom C_p), tan(delta) = 0.004 at 45 kHz; u = u_C + R_s (i - alpha w_dot); assumed (both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="0.7560763543508284"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="L" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="L: series inductance of each phase's resonant circuit, resonating with C_p at 45 kHz; L di/dt = v_s - R_L i - u; assumed (both phases alike)">
      <Real unit="H" displayUnit="mH" min="1e-6" max="1" start="0.0006685182730546322"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="R_L" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="R_L: resistance of the series coil, coil Q = 100 at 45 kHz; assumed (both phases alike)">
      <Real unit="Ohm" min="0" max="1e4" start="1.890190885877071"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="f_s" valueReference="11" causality="input" variability="continuous" description="f_s: switching frequency of the inverter, dtheta/dt = 2 pi f_s (theta continuous when f_s changes); envelope coupling: keep USMContact's f_s parameter equal">
      <Real unit="Hz" displayUnit="kHz" min="1000" max="1000000" start="45000"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="V_dc" valueReference="12" causality="input" variability="continuous" description="V_dc: DC-link voltage of the half bridges: square wave +-V_dc/2, fundamental amplitude (4/pi)(V_dc/2); start 65.3 V gives w_hat = 0.98 um at the rated contact load">
      <Real unit="V" min="0" max="10000" start="65.3"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="phase_shift" valueReference="13" causality="input" variability="continuous" description="Delta: phase shift of phase 2's carrier ahead of phase 1's, theta_2 = theta + Delta; phi_m is close to Delta near resonance (+90 deg: USMContact's ideal wave, rotor turns negative)">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="F_d1" valueReference="14" causality="input" variability="continuous" description="F_d1: instantaneous modal force of the contact on mode 1, m w1_ddot + d w1_dot + k w1 = alpha u1 + F_d1 (from USMContact with excitation = 2; formulation = 1)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="F_d2" valueReference="15" causality="input" variability="continuous" description="F_d2: instantaneous modal force of the contact on mode 2, m w2_ddot + d w2_dot + k w2 = alpha u2 + F_d2 (from USMContact with excitation = 2; formulation = 1)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="F_d1_sin" valueReference="16" causality="input" variability="continuous" description="F_d1_sin: fundamental coefficient of the contact's modal force on mode 1, F_d1 = F_d1_sin sin(theta_1) + F_d1_cos cos(theta_1), theta_1 the mode's own phase; in phase with the displacement (a stiffness: -k_c w_hat for a spring) (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="F_d1_cos" valueReference="17" causality="input" variability="continuous" description="F_d1_cos: fundamental coefficient of the contact's modal force on mode 1, F_d1 = F_d1_sin sin(theta_1) + F_d1_cos cos(theta_1), theta_1 the mode's own phase; in phase with the velocity (a damping: -d_c omega w_hat); mean power into the contact -omega w_hat F_cos/2 (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="F_d2_sin" valueReference="18" causality="input" variability="continuous" description="F_d2_sin: fundamental coefficient of the contact's modal force on mode 2, F_d2 = F_d2_sin sin(theta_2) + F_d2_cos cos(theta_2), theta_2 the mode's own phase; in phase with the displacement (a stiffness: -k_c w_hat for a spring) (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="F_d2_cos" valueReference="19" causality="input" variability="continuous" description="F_d2_cos: fundamental coefficient of the contact's modal force on mode 2, F_d2 = F_d2_sin sin(theta_2) + F_d2_cos cos(theta_2), theta_2 the mode's own phase; in phase with the velocity (a damping: -d_c omega w_hat); mean power into the contact -omega w_hat F_cos/2 (from USMContact's period-averaged mode; formulation = 2)">
      <Real unit="N" min="-1e6" max="1e6" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="theta" valueReference="20" causality="local" variability="continuous" initial="exact" description="theta: carrier phase of phase 1, dtheta/dt = 2 pi f_s; phase 2 switches on theta + Delta (both formulations); a state">
      <Real unit="rad" nominal="1" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="der(theta)" valueReference="21" causality="local" variability="continuous" description="dtheta/dt: 2 pi f_s">
      <Real unit="rad/s" derivative="21"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="inst_i1" valueReference="22" causality="local" variability="continuous" initial="exact" description="i1: current through the series coil of phase 1 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="der(inst_i1)" valueReference="23" causality="local" variability="continuous" description="dinst_i1/dt: L di1/dt = v_s1 - R_L i1 - u1">
      <Real unit="A/s" derivative="23"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="inst_uC1" valueReference="24" causality="local" variability="continuous" initial="exact" description="u_C1: voltage on the clamped capacitance of phase 1 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="der(inst_uC1)" valueReference="25" causality="local" variability="continuous" description="dinst_uC1/dt: C_p du_C1/dt = i1 - alpha w1_dot">
      <Real unit="V/s" derivative="25"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="inst_w1" valueReference="26" causality="local" variability="continuous" initial="exact" description="w1: modal displacement of mode 1 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="der(inst_w1)" valueReference="27" causality="local" variability="continuous" description="dinst_w1/dt: dw1/dt = w1_dot">
      <Real unit="m/s" derivative="27"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="inst_w1_dot" valueReference="28" causality="local" variability="continuous" initial="exact" description="w1_dot: modal velocity of mode 1 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="der(inst_w1_dot)" valueReference="29" causality="local" variability="continuous" description="dinst_w1_dot/dt: m dw1_dot/dt = alpha u1 - k w1 - d w1_dot + F_d1">
      <Real unit="m/s2" derivative="29"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="inst_i2" valueReference="30" causality="local" variability="continuous" initial="exact" description="i2: current through the series coil of phase 2 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="der(inst_i2)" valueReference="31" causality="local" variability="continuous" description="dinst_i2/dt: L di2/dt = v_s2 - R_L i2 - u2">
      <Real unit="A/s" derivative="31"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="inst_uC2" valueReference="32" causality="local" variability="continuous" initial="exact" description="u_C2: voltage on the clamped capacitance of phase 2 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="der(inst_uC2)" valueReference="33" causality="local" variability="continuous" description="dinst_uC2/dt: C_p du_C2/dt = i2 - alpha w2_dot">
      <Real unit="V/s" derivative="33"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="inst_w2" valueReference="34" causality="local" variability="continuous" initial="exact" description="w2: modal displacement of mode 2 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="der(inst_w2)" valueReference="35" causality="local" variability="continuous" description="dinst_w2/dt: dw2/dt = w2_dot">
      <Real unit="m/s" derivative="35"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="inst_w2_dot" valueReference="36" causality="local" variability="continuous" initial="exact" description="w2_dot: modal velocity of mode 2 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="der(inst_w2_dot)" valueReference="37" causality="local" variability="continuous" description="dinst_w2_dot/dt: m dw2_dot/dt = alpha u2 - k w2 - d w2_dot + F_d2">
      <Real unit="m/s2" derivative="37"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="env_q1_s" valueReference="38" causality="local" variability="continuous" initial="exact" description="Q1_s: sin component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="der(env_q1_s)" valueReference="39" causality="local" variability="continuous" description="denv_q1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="39"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="env_q1_c" valueReference="40" causality="local" variability="continuous" initial="exact" description="Q1_c: cos component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="der(env_q1_c)" valueReference="41" causality="local" variability="continuous" description="denv_q1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="41"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="env_w1_s" valueReference="42" causality="local" variability="continuous" initial="exact" description="W1_s: sin component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="der(env_w1_s)" valueReference="43" causality="local" variability="continuous" description="denv_w1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="43"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="env_w1_c" valueReference="44" causality="local" variability="continuous" initial="exact" description="W1_c: cos component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="der(env_w1_c)" valueReference="45" causality="local" variability="continuous" description="denv_w1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="45"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="env_q2_s" valueReference="46" causality="local" variability="continuous" initial="exact" description="Q2_s: sin component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="der(env_q2_s)" valueReference="47" causality="local" variability="continuous" description="denv_q2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="47"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="env_q2_c" valueReference="48" causality="local" variability="continuous" initial="exact" description="Q2_c: cos component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="der(env_q2_c)" valueReference="49" causality="local" variability="continuous" description="denv_q2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="49"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="env_w2_s" valueReference="50" causality="local" variability="continuous" initial="exact" description="W2_s: sin component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="der(env_w2_s)" valueReference="51" causality="local" variability="continuous" description="denv_w2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="51"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="env_w2_c" valueReference="52" causality="local" variability="continuous" initial="exact" description="W2_c: cos component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="der(env_w2_c)" valueReference="53" causality="local" variability="continuous" description="denv_w2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="53"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="w1" valueReference="54" causality="output" variability="continuous" description="w1: modal displacement of mode 1 (sine mode) for USMContact's input w1 (excitation = 2); envelope: Im{W1 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="w2" valueReference="55" causality="output" variability="continuous" description="w2: modal displacement of mode 2 (cosine mode) for USMContact's input w2; envelope: Im{W2 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="w1_dot" valueReference="56" causality="output" variability="continuous" description="w1_dot: modal velocity of mode 1 for USMContact's input w1_dot; envelope: Im{(j omega W1 + dW1/dt) exp(j theta)}">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="w2_dot" valueReference="57" causality="output" variability="continuous" description="w2_dot: modal velocity of mode 2 for USMContact's input w2_dot">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="w1_hat" valueReference="58" causality="output" variability="continuous" description="w1_hat = |W1|: amplitude of mode 1 for USMContact's input w1_hat (period-averaged mode); instantaneous: quadrature estimate sqrt(w1^2 + (w1_dot/omega)^2), exact for a pure sinusoid">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="w2_hat" valueReference="59" causality="output" variability="continuous" description="w2_hat = |W2|: amplitude of mode 2 for USMContact's input w2_hat">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="phi_m" valueReference="60" causality="output" variability="continuous" description="phi_m = arg W2 - arg W1 in (-pi, pi]: temporal phase of mode 2 against mode 1, for USMContact's input phi_m; instantaneous: from the quadrature estimates">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="i1" valueReference="61" causality="output" variability="continuous" description="i1: inverter (coil) current of phase 1; envelope: Im{I1 exp(j theta)}">
      <Real unit="A"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="i2" valueReference="62" causality="output" variability="continuous" description="i2: inverter (coil) current of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="v_s1" valueReference="63" causality="output" variability="continuous" description="v_s1: inverter output voltage of phase 1 (square wave or fundamental; envelope: the fundamental)">
      <Real unit="V"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="v_s2" valueReference="64" causality="output" variability="continuous" description="v_s2: inverter output voltage of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="u1" valueReference="65" causality="output" variability="continuous" description="u1 = u_C1 + R_s (i1 - alpha w1_dot): terminal voltage of phase 1's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="u2" valueReference="66" causality="output" variability="continuous" description="u2: terminal voltage of phase 2's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="i1_hat" valueReference="67" causality="output" variability="continuous" description="i1_hat = |I1|: current amplitude of phase 1 (fundamental); instantaneous: quadrature estimate sqrt(i1^2 + (di1/dt/omega)^2)">
      <Real unit="A"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="i2_hat" valueReference="68" causality="output" variability="continuous" description="i2_hat = |I2|: current amplitude of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="u1_hat" valueReference="69" causality="output" variability="continuous" description="u1_hat = |U1|: terminal-voltage amplitude of phase 1 (fundamental); instantaneous: quadrature estimate">
      <Real unit="V"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="u2_hat" valueReference="70" causality="output" variability="continuous" description="u2_hat = |U2|: terminal-voltage amplitude of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="P_in" valueReference="71" causality="output" variability="continuous" description="P_in = v_s1 i1 + v_s2 i2: electrical input power from the DC link (instantaneous; envelope: carrier-period mean (1/2) Re{V I*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="P_copper" valueReference="72" causality="output" variability="continuous" description="P_copper = R_L (i1^2 + i2^2): coil losses (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="P_dielectric" valueReference="73" causality="output" variability="continuous" description="P_dielectric = R_s ((i1 - alpha w1_dot)^2 + (i2 - alpha w2_dot)^2): dielectric losses of the ceramics (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="P_damping" valueReference="74" causality="output" variability="continuous" description="P_damping = d (w1_dot^2 + w2_dot^2): mechanical losses of the modes (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="P_contact" valueReference="75" causality="output" variability="continuous" description="P_contact = -(F_d1 w1_dot + F_d2 w2_dot): power the stator gives to the contact, USMContact's p_n + p_t (envelope: mean -(1/2) Re{F V*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="P_loss" valueReference="76" causality="local" variability="continuous" description="P_loss = P_copper + P_dielectric + P_damping: all losses of stator and inverter">
      <Real unit="W"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="E" valueReference="77" causality="local" variability="continuous" description="E: stored energy of both phases, (1/2)(L i^2 + C_p u_C^2 + m w_dot^2 + k w^2) summed; envelope: (1/4)(|Q - alpha W|^2/C_p + k|W|^2 + omega^2 (L|Q|^2 + m|W|^2)), the carrier-period mean in steady state and the energy the envelope equation conserves (P_in = P_loss + P_contact + dE/dt exactly)">
      <Real unit="J" displayUnit="mJ"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="dE_dt" valueReference="78" causality="local" variability="continuous" description="dE/dt: instantaneous: computed from the state derivatives, so P_in = P_loss + P_contact + dE_dt checks the energy chain; envelope: P_in - P_loss - P_contact, the time derivative of the envelope's E at held inputs">
      <Real unit="W"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="E_in" valueReference="79" causality="output" variability="continuous" initial="exact" description="E_in = integral of P_in dt since initialisation: electrical input energy. Co-Simulation: integrated in each doStep along the exact propagation (Van Loan's block exponential, to rounding); Model Exchange: not integrated, stays at 0 (integrate P_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="E_copper" valueReference="80" causality="output" variability="continuous" initial="exact" description="E_copper = integral of P_copper dt: coil losses since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="E_dielectric" valueReference="81" causality="output" variability="continuous" initial="exact" description="E_dielectric = integral of P_dielectric dt: dielectric losses since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="E_damping" valueReference="82" causality="output" variability="continuous" initial="exact" description="E_damping = integral of P_damping dt: mechanical losses of the modes since initialisation (integrated as E_in)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="E_contact" valueReference="83" causality="output" variability="continuous" initial="exact" description="E_contact = integral of P_contact dt: work delivered to the contact since initialisation, with the modal forces as the stator holds them over each step (integrated as E_in); E_in + E_retune = E_copper + E_dielectric + E_damping + E_contact + E - E(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="E_contact_envelope" valueReference="84" causality="output" variability="continuous" initial="exact" description="Envelope: the part of E_contact done along the envelope's own rate, integral of -(1/2) Re{F W_dot*} dt (the in-phase force working along dw_hat/dt: taken up and returned by the contact layer, not in USMContact's period-averaged p_n + p_t at held w_hat); E_contact - E_contact_envelope is the mean power -(1/2) Re{F (j omega W)*} the contact books. 0 in the instantaneous formulation. Co-Simulation only, as E_in">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="E_retune" valueReference="85" causality="output" variability="continuous" initial="exact" description="Envelope: the sum of the jumps of E at communication points where f_s was changed (E's kinetic part (1/4) omega^2 (L|Q|^2 + m|W|^2) follows omega at the same phasors); E_in + E_retune = E_copper + E_dielectric + E_damping + E_contact + E - E(0). 0 in the instantaneous formulation. Co-Simulation only">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="P_contact_envelope" valueReference="86" causality="output" variability="continuous" description="Envelope: the part of P_contact along the envelope's own rate, -(1/2) Re{F W_dot*} (W_dot = dW/dt, 0 in steady state); P_contact - P_contact_envelope = -(1/2) Re{F (j omega W)*} is USMContact's period-averaged p_n + p_t at the same w_hat. 0 in the instantaneous formulation">
      <Real unit="W"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="55" dependencies="21 27 43 45"/>
      <Unknown index="56" dependencies="21 35 51 53"/>
      <Unknown index="57" dependencies="12 13 17 18 21 29 39 41 43 45"/>
      <Unknown index="58" dependencies="12 13 14 19 20 21 37 47 49 51 53"/>
      <Unknown index="59" dependencies="12 27 29 43 45"/>
      <Unknown index="60" dependencies="12 35 37 51 53"/>
      <Unknown index="61" dependencies="12 27 29 35 37 43 45 51 53"/>
      <Unknown index="62" dependencies="12 13 17 18 21 23 39 41 43 45"/>
      <Unknown index="63" dependencies="12 13 14 19 20 21 31 47 49 51 53"/>
      <Unknown index="64" dependencies="13 21"/>
      <Unknown index="65" dependencies="13 14 21"/>
      <Unknown index="66" dependencies="12 13 17 18 21 23 25 29 39 41 43 45"/>
      <Unknown index="67" dependencies="12 13 14 19 20 21 31 33 37 47 49 51 53"/>
      <Unknown index="68" dependencies="12 13 17 18 21 23 25 29 39 41 43 45"/>
      <Unknown index="69" dependencies="12 13 14 19 20 21 31 33 37 47 49 51 53"/>
      <Unknown index="70" dependencies="12 13 15 17 18 21 23 25 27 29 39 41 43 45"/>
      <Unknown index="71" dependencies="12 13 14 16 19 20 21 31 33 35 37 47 49 51 53"/>
      <Unknown index="72" dependencies="12 13 14 17 18 19 20 21 23 31 39 41 43 45 47 49 51 53"/>
      <Unknown index="73" dependencies="12 13 14 17 18 19 20 21 23 31 39 41 43 45 47 49 51 53"/>
      <Unknown index="74" dependencies="12 13 14 17 18 19 20 21 23 29 31 37 39 41 43 45 47 49 51 53"/>
      <Unknown index="75" dependencies="12 13 14 17 18 19 20 21 29 37 39 41 43 45 47 49 51 53"/>
      <Unknown index="76" dependencies="12 13 14 15 16 17 18 19 20 21 29 37 39 41 43 45 47 49 51 53"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies="12 13 14 15 16 17 18 19 20 21 29 37 39 41 43 45 47 49 51 53"/>
    </Outputs>
    <!-- dependenciesKind where the equations are linear in a known (the instantaneous
         formulation's phases, stator/physics instantaneous.rs phase_rhs: L di/dt =
         v_s - R_L i - u, C_p du_C/dt = i - alpha w_dot, dw/dt = w_dot, m dw_dot/dt =
         alpha u - k w - d w_dot + F_d, u = u_C + R_s (i - alpha w_dot)): the factors are
         fixed parameters (zero in the envelope formulation, where these states are held:
         fixed too, the formulation being a fixed parameter); dtheta/dt = 2 pi f_s: the
         constant factor 2 pi. The source voltage is nonlinear in theta (square wave or
         sine), so V_dc, theta and phase_shift stay "dependent"; so does every known of
         the envelope formulation, whose factors depend on omega = 2 pi f_s, an input. -->
    <Derivatives>
      <Unknown index="22" dependencies="12" dependenciesKind="constant"/>
      <Unknown index="24" dependencies="13 21 23 25 29" dependenciesKind="dependent dependent fixed fixed fixed"/>
      <Unknown index="26" dependencies="23 29" dependenciesKind="fixed fixed"/>
      <Unknown index="28" dependencies="29" dependenciesKind="fixed"/>
      <Unknown index="30" dependencies="15 23 25 27 29" dependenciesKind="fixed fixed fixed fixed fixed"/>
      <Unknown index="32" dependencies="13 14 21 31 33 37" dependenciesKind="dependent dependent dependent fixed fixed fixed"/>
      <Unknown index="34" dependencies="31 37" dependenciesKind="fixed fixed"/>
      <Unknown index="36" dependencies="37" dependenciesKind="fixed"/>
      <Unknown index="38" dependencies="16 31 33 35 37" dependenciesKind="fixed fixed fixed fixed fixed"/>
      <Unknown index="40" dependencies="12 13 17 18 39 41 43 45"/>
      <Unknown index="42" dependencies="12 13 17 18 39 41 43 45"/>
      <Unknown index="44" dependencies="12 13 17 18 39 41 43 45"/>
      <Unknown index="46" dependencies="12 13 17 18 39 41 43 45"/>
      <Unknown index="48" dependencies="12 13 14 19 20 47 49 51 53"/>
      <Unknown index="50" dependencies="12 13 14 19 20 47 49 51 53"/>
      <Unknown index="52" dependencies="12 13 14 19 20 47 49 51 53"/>
      <Unknown index="54" dependencies="12 13 14 19 20 47 49 51 53"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="22"/>
      <Unknown index="24"/>
      <Unknown index="26"/>
      <Unknown index="28"/>
      <Unknown index="30"/>
      <Unknown index="32"/>
      <Unknown index="34"/>
      <Unknown index="36"/>
      <Unknown index="38"/>
      <Unknown index="40"/>
      <Unknown index="42"/>
      <Unknown index="44"/>
      <Unknown index="46"/>
      <Unknown index="48"/>
      <Unknown index="50"/>
      <Unknown index="52"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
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
      <Unknown index="87"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
