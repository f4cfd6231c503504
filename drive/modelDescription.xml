<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth for USMDrive's variables: drive/build.rs reads
     this file through fmi2_codegen and generates the value references, the
     variable table and the GUID check. Value references follow the order of
     the ScalarVariables (0-based). Parameters keep USMStator's and
     USMContact's names, units, defaults and ranges (USMContact's excitation
     and contact_mode are fixed by formulation). The state vector is the union
     of both formulations' stator states (theta, inst_*, env_*, as USMStator)
     and the rotor's (w_R, w_R_dot, omega_R, phi_R); the formulation not
     selected keeps its states at their start values with zero derivatives.
     ModelStructure dependencies are the union over both formulations, as
     coarse as "every state and input" where the coupling makes them so. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="USMDrive"
  guid="{a88eb69b-a2d4-4203-baf1-da84453d8497}"
  description="The whole rotary travelling-wave ultrasonic motor (Maas, Ide, Grotstollen) as one plant: the two-phase series-L resonant inverter, the piezoelectric stator (USMStator's physics) and the stator/rotor contact with the rotor (USMContact's physics), coupled inside one implicit solver, so that the result does not depend on the importer's communication step. Formulation 2 (envelope, default) or 1 (instantaneous). Co-Simulation: ROS34PW2 with error control at the experiment's tolerance (DefaultExperiment's otherwise), in the envelope formulation at most 1e-8 so that the energy ledger closes to 1e-8 of the input, with the exact Jacobian; a step beyond 20 000 solver attempts returns fmi2Discard with the state unchanged; Model Exchange: directional derivatives of the state derivatives exact, the square wave's switchings time events (formulation 1). Model Exchange with forward Euler is stable only for steps below 2.2e-7 s (envelope) or 5.1e-8 s (instantaneous) at the start values, h &lt; min -2 Re(lambda)/|lambda|^2 over the eigenvalues of the Jacobian (at rest the self-locking creep of the still stator, 2 J v_lock/(mu F_N R_w^2), sets the envelope's); above, the FMU logs one warning in the category logExplicitStability once the states diverge."
  author="USMContact developers"
  version="0.1.0"
  generationTool="USMDrive drive/build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="USMDrive"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="USMDrive"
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
    <Unit name="1" />
    <Unit name="s"><BaseUnit s="1" /></Unit>
    <Unit name="Hz"><BaseUnit s="-1" />
      <DisplayUnit name="kHz" factor="1e-3" />
    </Unit>
    <Unit name="rad"><BaseUnit rad="1" />
      <DisplayUnit name="deg" factor="57.29577951308232" />
    </Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1" />
      <DisplayUnit name="rpm" factor="9.549296585513721" />
    </Unit>
    <Unit name="m"><BaseUnit m="1" />
      <DisplayUnit name="um" factor="1e6" />
      <DisplayUnit name="mm" factor="1e3" />
    </Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1" />
      <DisplayUnit name="mm/s" factor="1e3" />
    </Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2" /></Unit>
    <Unit name="kg"><BaseUnit kg="1" /></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2" /></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2" />
      <DisplayUnit name="N/mm" factor="1e-3" />
    </Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1" /></Unit>
    <Unit name="N/V"><BaseUnit s="1" A="1" m="-1" /></Unit>
    <Unit name="A"><BaseUnit A="1" /></Unit>
    <Unit name="A/s"><BaseUnit A="1" s="-1" /></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1" /></Unit>
    <Unit name="V/m"><BaseUnit kg="1" m="1" s="-3" A="-1" /></Unit>
    <Unit name="V/s"><BaseUnit kg="1" m="2" s="-4" A="-1" /></Unit>
    <Unit name="C"><BaseUnit s="1" A="1" />
      <DisplayUnit name="uC" factor="1e6" />
    </Unit>
    <Unit name="F"><BaseUnit kg="-1" m="-2" s="4" A="2" />
      <DisplayUnit name="nF" factor="1e9" />
    </Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2" />
      <DisplayUnit name="mH" factor="1e3" />
    </Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2" /></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3" /></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2" />
      <DisplayUnit name="mJ" factor="1e3" />
    </Unit>
    <Unit name="1/m"><BaseUnit m="-1" /></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2" /></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2" /></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2" /></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="formulation" description="Formulation of the motor">
      <Enumeration>
        <Item name="instantaneous" value="1" description="every carrier period resolved, states inst_*, couples to USMContact with excitation = 2 through w1, w2, w1_dot, w2_dot and F_d1, F_d2" />
        <Item name="envelope" value="2" description="carrier-free phasors relative to the carrier phase theta, states env_*, couples to USMContact's period-averaged mode through w1_hat, w2_hat, phi_m and F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos" />
      </Enumeration>
    </SimpleType>
    <SimpleType name="waveform" description="Inverter output waveform">
      <Enumeration>
        <Item name="square" value="1" description="half-bridge +-V_dc/2, + for theta_p mod 2 pi in [0, pi) (Model Exchange: its switching instants are time events)" />
        <Item name="fundamental" value="2" description="(4/pi)(V_dc/2) sin(theta_p) only" />
      </Enumeration>
    </SimpleType>
    <SimpleType name="contact_law" description="Contact law of the layer">
      <Enumeration>
        <Item name="rigid" value="1" description="tangentially rigid layer, the paper's equations (6)-(12): sliding wherever v_h differs from v_R"/>
        <Item name="compliant" value="2" description="tangentially compliant layer of stiffness cT_k with stick zones (docs/contact-model.md 11; needs formulation = 2)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Initialisation, mode changes, resets" />
    <Category name="logStatusWarning" description="Calls that return fmi2Warning" />
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard" />
    <Category name="logStatusError" description="Calls that return fmi2Error" />
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal" />
    <Category name="logExplicitStability" description="Model Exchange: one message (status fmi2Warning in the logger; every call still returns fmi2OK) when the importer's steps are forward Euler steps above the explicit stability limit the FMU computes from its Jacobian (h &lt; min -2 Re(lambda)/|lambda|^2 over its eigenvalues lambda) and the states diverge: the results are then wrong; on with loggingOn, or by name in fmi2SetDebugLogging" />
    <Category name="logAll" description="Everything, including every call" />
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="0.02" tolerance="1e-6" stepSize="1e-3"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time t">
      <Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="formulation" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Formulation of the whole motor, one of two items (any other value is refused with fmi2Error): 1 = instantaneous: every carrier period resolved (states inst_*), the contact driven by the modal motion w1, w2, w1_dot, w2_dot and acting back through F_d1, F_d2 (USMStator formulation 1 + USMContact excitation 2); 2 = envelope: carrier-free phasors relative to the carrier phase theta (states env_*), the contact period-averaged at w1_hat, w2_hat, phi_m and acting back through its fundamental coefficients (USMStator formulation 2 + USMContact contact_mode 2). The states of the other formulation stay at their start values with zero derivatives">
      <Integer min="1" max="2" start="2"/></ScalarVariable>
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
    <!-- 21 --><ScalarVariable name="n" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="n: number of wavelengths (nodal diameters) on the contact circle, k = n/R_w (Table I)">
      <Real unit="1" min="1" max="100" start="11"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="a" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="a: distance of the stator surface from the neutral plane, v_h = -a dw/dx dot (Table I)">
      <Real unit="m" displayUnit="mm" min="1e-6" max="0.05" start="4.5e-3"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="cN_k" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="c_N/k: stiffness of the contact layer, p = c_N (w_hat cos kx - w_R) (6) (Table I: 8950 N/mm)">
      <Real unit="N/m" displayUnit="N/mm" min="1e4" max="1e10" start="8.95e6"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="R_w" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="R_w: mean radius of the contact area, v_R = omega_R R_w (Table I)">
      <Real unit="m" displayUnit="mm" min="1e-3" max="1" start="0.044"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="mu" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="mu: Coulomb friction coefficient, tau = mu p sgn(slip) (7) (Table I)">
      <Real unit="1" min="0" max="1" start="0.12"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="m_R" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="m_R: rotor mass in (9); assumed (not in Table I)">
      <Real unit="kg" min="1e-4" max="100" start="0.1"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="d_Z" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="d_Z: axial damping in (9), about 15 % of critical; assumed (not in Table I)">
      <Real unit="N.s/m" min="0" max="1e6" start="2000"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="J" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="J: inertia of rotor and load in (10); assumed rotor alone (not in Table I)">
      <Real unit="kg.m2" min="1e-10" max="10" start="1e-4"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="v_lock" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="v_lock: crest speed below which the self-locking treatment of a still stator acts (creep at most v_lock/R_w under a holding load up to mu F_N R_w); pure Coulomb above; assumed (not in the paper)">
      <Real unit="m/s" displayUnit="mm/s" min="1e-9" max="1e-2" start="1e-4"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="equilibrium_start" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="Start at axial equilibrium: w_R with F_Rz = F_N on the still stator (the initial modal amplitudes 0, as USMContact's equilibrium_start with w1_hat = w2_hat = 0), w_R_dot = 0; false: the states' start values">
      <Boolean start="true"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="V_dc" valueReference="30" causality="input" variability="continuous" description="V_dc: DC-link voltage of the half bridges: square wave +-V_dc/2, fundamental amplitude (4/pi)(V_dc/2); start 65.3 V gives w_hat = 0.98 um at the rated contact load">
      <Real unit="V" min="0" max="10000" start="65.3"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="f_s" valueReference="31" causality="input" variability="continuous" description="f_s: switching frequency of the inverter, dtheta/dt = 2 pi f_s (theta continuous when f_s changes); the carrier of the stator and of the contact alike">
      <Real unit="Hz" displayUnit="kHz" min="1000" max="1000000" start="45000"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="phase_shift" valueReference="32" causality="input" variability="continuous" description="Delta: phase shift of phase 2's carrier ahead of phase 1's, theta_2 = theta + Delta; phi_m is close to Delta near resonance (+90 deg: USMContact's ideal wave, rotor turns negative)">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="k_drift" valueReference="33" causality="input" variability="continuous" description="k_drift: relative drift of the modal stiffness of both modes, k_i (1 + k_drift) (the resonance moving with temperature or wear, for frequency tracking: f_m moves by about k_drift/2); range +-0.2, +-10 % in f_m, beyond any drift of a working stator; at held states a change moves E by the potential energy, booked in E_retune">
      <Real unit="1" min="-0.2" max="0.2" start="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="V_ratio2" valueReference="34" causality="input" variability="continuous" description="V_ratio2: amplitude of phase 2's inverter relative to phase 1's: phase 2's half bridge on its own DC link V_ratio2 V_dc (square wave +-V_ratio2 V_dc/2, fundamental (4/pi) V_ratio2 V_dc/2), for wave-symmetry control; 0 switches phase 2 off (a standing wave), 2 is twice phase 1's voltage, more than any correction for modes a few percent apart">
      <Real unit="1" min="0" max="2" start="1"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="F_N" valueReference="35" causality="input" variability="continuous" description="F_N: axial force applied to the rotor (disc spring), (9) (Table I: 400 N)">
      <Real unit="N" min="0" max="1e4" start="400"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="M_L" valueReference="36" causality="input" variability="continuous" description="M_L: load torque on the rotor, J domega_R/dt = M_R - M_L (10); same sign as M_R when it brakes">
      <Real unit="N.m" min="-1e4" max="1e4" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="theta" valueReference="37" causality="local" variability="continuous" initial="exact" description="theta: carrier phase of phase 1, dtheta/dt = 2 pi f_s; phase 2 switches on theta + Delta (both formulations); a state">
      <Real unit="rad" nominal="1" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="der(theta)" valueReference="38" causality="local" variability="continuous" description="dtheta/dt: 2 pi f_s">
      <Real unit="rad/s" derivative="38"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="inst_i1" valueReference="39" causality="local" variability="continuous" initial="exact" description="i1: current through the series coil of phase 1 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="der(inst_i1)" valueReference="40" causality="local" variability="continuous" description="dinst_i1/dt: L1 di1/dt = v_s1 - R_L1 i1 - u1">
      <Real unit="A/s" derivative="40"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="inst_uC1" valueReference="41" causality="local" variability="continuous" initial="exact" description="u_C1: voltage on the clamped capacitance of phase 1 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="der(inst_uC1)" valueReference="42" causality="local" variability="continuous" description="dinst_uC1/dt: C_p1 du_C1/dt = i1 - alpha1 w1_dot">
      <Real unit="V/s" derivative="42"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="inst_w1" valueReference="43" causality="local" variability="continuous" initial="exact" description="w1: modal displacement of mode 1 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="der(inst_w1)" valueReference="44" causality="local" variability="continuous" description="dinst_w1/dt: dw1/dt = w1_dot">
      <Real unit="m/s" derivative="44"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="inst_w1_dot" valueReference="45" causality="local" variability="continuous" initial="exact" description="w1_dot: modal velocity of mode 1 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="der(inst_w1_dot)" valueReference="46" causality="local" variability="continuous" description="dinst_w1_dot/dt: m1 dw1_dot/dt = alpha1 u1 - k1 (1 + k_drift) w1 - d1 w1_dot + F_d1">
      <Real unit="m/s2" derivative="46"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="inst_i2" valueReference="47" causality="local" variability="continuous" initial="exact" description="i2: current through the series coil of phase 2 (instantaneous formulation; constant in the envelope); a state">
      <Real unit="A" nominal="0.6" start="0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="der(inst_i2)" valueReference="48" causality="local" variability="continuous" description="dinst_i2/dt: L2 di2/dt = v_s2 - R_L2 i2 - u2">
      <Real unit="A/s" derivative="48"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="inst_uC2" valueReference="49" causality="local" variability="continuous" initial="exact" description="u_C2: voltage on the clamped capacitance of phase 2 (instantaneous); a state">
      <Real unit="V" nominal="150" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="der(inst_uC2)" valueReference="50" causality="local" variability="continuous" description="dinst_uC2/dt: C_p2 du_C2/dt = i2 - alpha2 w2_dot">
      <Real unit="V/s" derivative="50"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="inst_w2" valueReference="51" causality="local" variability="continuous" initial="exact" description="w2: modal displacement of mode 2 (instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="der(inst_w2)" valueReference="52" causality="local" variability="continuous" description="dinst_w2/dt: dw2/dt = w2_dot">
      <Real unit="m/s" derivative="52"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="inst_w2_dot" valueReference="53" causality="local" variability="continuous" initial="exact" description="w2_dot: modal velocity of mode 2 (instantaneous); a state">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.3" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="der(inst_w2_dot)" valueReference="54" causality="local" variability="continuous" description="dinst_w2_dot/dt: m2 dw2_dot/dt = alpha2 u2 - k2 (1 + k_drift) w2 - d2 w2_dot + F_d2">
      <Real unit="m/s2" derivative="54"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="env_q1_s" valueReference="55" causality="local" variability="continuous" initial="exact" description="Q1_s: sin component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="der(env_q1_s)" valueReference="56" causality="local" variability="continuous" description="denv_q1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="56"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="env_q1_c" valueReference="57" causality="local" variability="continuous" initial="exact" description="Q1_c: cos component of the phasor of the charge through the coil of phase 1, q1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="der(env_q1_c)" valueReference="58" causality="local" variability="continuous" description="denv_q1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="58"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="env_w1_s" valueReference="59" causality="local" variability="continuous" initial="exact" description="W1_s: sin component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="der(env_w1_s)" valueReference="60" causality="local" variability="continuous" description="denv_w1_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="60"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="env_w1_c" valueReference="61" causality="local" variability="continuous" initial="exact" description="W1_c: cos component of the phasor of the modal displacement of phase 1, w1 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="der(env_w1_c)" valueReference="62" causality="local" variability="continuous" description="denv_w1_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="62"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="env_q2_s" valueReference="63" causality="local" variability="continuous" initial="exact" description="Q2_s: sin component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="der(env_q2_s)" valueReference="64" causality="local" variability="continuous" description="denv_q2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="64"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="env_q2_c" valueReference="65" causality="local" variability="continuous" initial="exact" description="Q2_c: cos component of the phasor of the charge through the coil of phase 2, q2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="C" displayUnit="uC" nominal="2e-6" start="0"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="der(env_q2_c)" valueReference="66" causality="local" variability="continuous" description="denv_q2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="A" derivative="66"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="env_w2_s" valueReference="67" causality="local" variability="continuous" initial="exact" description="W2_s: sin component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="der(env_w2_s)" valueReference="68" causality="local" variability="continuous" description="denv_w2_s/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="68"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="env_w2_c" valueReference="69" causality="local" variability="continuous" initial="exact" description="W2_c: cos component of the phasor of the modal displacement of phase 2, w2 = Q_s sin(theta) + Q_c cos(theta) (envelope formulation; constant in the instantaneous); a state">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="der(env_w2_c)" valueReference="70" causality="local" variability="continuous" description="denv_w2_c/dt: (2 j omega M + D) dZ/dt = F - (K - omega^2 M + j omega D) Z (slowly varying envelope)">
      <Real unit="m/s" derivative="70"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="w_R" valueReference="71" causality="output" variability="continuous" initial="approx" description="w_R: axial rotor position, separation of the undeformed contact layer from the stator surface at w = 0 (state of (9)); at initialisation the axial equilibrium when equilibrium_start">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="der(w_R)" valueReference="72" causality="local" variability="continuous" description="dw_R/dt">
      <Real unit="m/s" derivative="72"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="w_R_dot" valueReference="73" causality="local" variability="continuous" initial="approx" description="w_R_dot: axial rotor velocity (state of (9)); 0 at initialisation when equilibrium_start. Nominal 0.06 m/s = w_R nominal times the axial contact mode (about 2 pi 10 kHz), so the solver weighs position and velocity errors of that mode alike">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.06" start="0"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="der(w_R_dot)" valueReference="74" causality="local" variability="continuous" description="d2w_R/dt2 = (F_Rz - F_N - d_Z w_R_dot)/m_R (9)">
      <Real unit="m/s2" derivative="74"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="omega_R" valueReference="75" causality="local" variability="continuous" initial="exact" description="omega_R: rotor angular velocity (state of (10)), v_R = omega_R R_w">
      <Real unit="rad/s" displayUnit="rpm" nominal="1" start="0"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="der(omega_R)" valueReference="76" causality="local" variability="continuous" description="domega_R/dt = (M_R - M_L)/J (10)">
      <Real unit="rad/s2" derivative="76"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="phi_R" valueReference="77" causality="output" variability="continuous" initial="exact" description="phi_R: rotor angle, dphi_R/dt = omega_R (for position control); a state">
      <Real unit="rad" nominal="1" start="0"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="der(phi_R)" valueReference="78" causality="local" variability="continuous" description="dphi_R/dt = omega_R">
      <Real unit="rad/s" derivative="78"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="M_R" valueReference="79" causality="output" variability="continuous" description="M_R: driving torque of the contact on the rotor (8); envelope: its carrier-period mean (USMContact contact_mode 2)">
      <Real unit="N.m"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="F_Rz" valueReference="80" causality="output" variability="continuous" description="F_Rz: axial contact force (9); envelope: its carrier-period mean">
      <Real unit="N"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="w1_hat" valueReference="81" causality="output" variability="continuous" description="w1_hat = |W1|: amplitude of mode 1 for USMContact's input w1_hat (period-averaged mode); instantaneous: quadrature estimate sqrt(w1^2 + (w1_dot/omega)^2), exact for a pure sinusoid">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="w2_hat" valueReference="82" causality="output" variability="continuous" description="w2_hat = |W2|: amplitude of mode 2 for USMContact's input w2_hat">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="phi_m" valueReference="83" causality="output" variability="continuous" description="phi_m = arg W2 - arg W1 in (-pi, pi]: temporal phase of mode 2 against mode 1, for USMContact's input phi_m; instantaneous: from the quadrature estimates">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="i1_hat" valueReference="84" causality="output" variability="continuous" description="i1_hat = |I1|: current amplitude of phase 1 (fundamental); instantaneous: quadrature estimate sqrt(i1^2 + (di1/dt/omega)^2)">
      <Real unit="A"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="i2_hat" valueReference="85" causality="output" variability="continuous" description="i2_hat = |I2|: current amplitude of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="u1_hat" valueReference="86" causality="output" variability="continuous" description="u1_hat = |U1|: terminal-voltage amplitude of phase 1 (fundamental); instantaneous: quadrature estimate">
      <Real unit="V"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="u2_hat" valueReference="87" causality="output" variability="continuous" description="u2_hat = |U2|: terminal-voltage amplitude of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="v_s1" valueReference="88" causality="output" variability="continuous" description="v_s1: inverter output voltage of phase 1 (square wave or fundamental; envelope: the fundamental)">
      <Real unit="V"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="v_s2" valueReference="89" causality="output" variability="continuous" description="v_s2: inverter output voltage of phase 2">
      <Real unit="V"/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="u1" valueReference="90" causality="output" variability="continuous" description="u1 = u_C1 + R_s1 (i1 - alpha1 w1_dot): terminal voltage of phase 1's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="u2" valueReference="91" causality="output" variability="continuous" description="u2: terminal voltage of phase 2's ceramic">
      <Real unit="V"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="i1" valueReference="92" causality="output" variability="continuous" description="i1: inverter (coil) current of phase 1; envelope: Im{I1 exp(j theta)}">
      <Real unit="A"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="i2" valueReference="93" causality="output" variability="continuous" description="i2: inverter (coil) current of phase 2">
      <Real unit="A"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="w1" valueReference="94" causality="output" variability="continuous" description="w1: modal displacement of mode 1 (sine mode) for USMContact's input w1 (excitation = 2); envelope: Im{W1 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="w2" valueReference="95" causality="output" variability="continuous" description="w2: modal displacement of mode 2 (cosine mode) for USMContact's input w2; envelope: Im{W2 exp(j theta)}">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="w1_dot" valueReference="96" causality="output" variability="continuous" description="w1_dot: modal velocity of mode 1 for USMContact's input w1_dot; envelope: Im{(j omega W1 + dW1/dt) exp(j theta)}">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="w2_dot" valueReference="97" causality="output" variability="continuous" description="w2_dot: modal velocity of mode 2 for USMContact's input w2_dot">
      <Real unit="m/s" displayUnit="mm/s"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="P_in" valueReference="98" causality="output" variability="continuous" description="P_in = v_s1 i1 + v_s2 i2: electrical input power from the DC link (instantaneous; envelope: carrier-period mean (1/2) Re{V I*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="P_copper" valueReference="99" causality="output" variability="continuous" description="P_copper = R_L1 i1^2 + R_L2 i2^2: coil losses (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="P_dielectric" valueReference="100" causality="output" variability="continuous" description="P_dielectric = R_s1 (i1 - alpha1 w1_dot)^2 + R_s2 (i2 - alpha2 w2_dot)^2: dielectric losses of the ceramics (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="P_damping" valueReference="101" causality="output" variability="continuous" description="P_damping = d1 w1_dot^2 + d2 w2_dot^2: mechanical losses of the modes (envelope: mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="P_contact" valueReference="102" causality="output" variability="continuous" description="P_contact = -(F_d1 w1_dot + F_d2 w2_dot): power the stator gives to the contact, USMContact's p_n + p_t (envelope: mean -(1/2) Re{F V*})">
      <Real unit="W"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="P_contact_envelope" valueReference="103" causality="output" variability="continuous" description="Envelope: the part of P_contact along the envelope's own rate, -(1/2) Re{F W_dot*} (W_dot = dW/dt, 0 in steady state); P_contact - P_contact_envelope = -(1/2) Re{F (j omega W)*} is USMContact's period-averaged p_n + p_t at the same w_hat. 0 in the instantaneous formulation">
      <Real unit="W"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="p_t" valueReference="104" causality="output" variability="continuous" description="p_t: tangential input power of the contact (12) (envelope: carrier-period mean)">
      <Real unit="W"/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="p_n" valueReference="105" causality="output" variability="continuous" description="p_n: normal input power of the contact (11) (envelope: carrier-period mean, 0 at constant w_R)">
      <Real unit="W"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="P_m" valueReference="106" causality="output" variability="continuous" description="P_m = M_R omega_R: mechanical power of the contact on the rotor">
      <Real unit="W"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="P_friction" valueReference="107" causality="output" variability="continuous" description="P_friction = p_t - P_m: friction loss of the contact (&gt;= 0)">
      <Real unit="W"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="P_load" valueReference="108" causality="output" variability="continuous" description="P_load = M_L omega_R: power delivered to the load">
      <Real unit="W"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="P_axial" valueReference="109" causality="output" variability="continuous" description="P_axial = F_Rz w_R_dot: power of the axial contact force on the rotor">
      <Real unit="W"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="P_axial_damping" valueReference="110" causality="output" variability="continuous" description="P_axial_damping = d_Z w_R_dot^2: axial damping loss (9)">
      <Real unit="W"/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="P_preload" valueReference="111" causality="output" variability="continuous" description="P_preload = F_N w_R_dot: power against the preload F_N">
      <Real unit="W"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="E_stored" valueReference="112" causality="output" variability="continuous" description="E_stored = E_stator + (1/2) J omega_R^2 + (1/2) m_R w_R_dot^2: energy stored in the drive; E_stator as USMStator's E (envelope: (1/4)(|Q - alpha W|^2/C_p + k|W|^2 + omega^2 (L|Q|^2 + m|W|^2)))">
      <Real unit="J" displayUnit="mJ"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="E_in" valueReference="113" causality="output" variability="continuous" initial="exact" description="E_in = integral of P_in dt since initialisation: electrical input energy. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="E_copper" valueReference="114" causality="output" variability="continuous" initial="exact" description="E_copper = integral of P_copper dt: coil losses. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="E_dielectric" valueReference="115" causality="output" variability="continuous" initial="exact" description="E_dielectric = integral of P_dielectric dt: dielectric losses of the ceramics. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="E_damping" valueReference="116" causality="output" variability="continuous" initial="exact" description="E_damping = integral of P_damping dt: modal damping losses. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="E_contact" valueReference="117" causality="output" variability="continuous" initial="exact" description="E_contact = integral of P_contact dt: work of the stator on the contact. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="E_contact_envelope" valueReference="118" causality="output" variability="continuous" initial="exact" description="E_contact_envelope = envelope: integral of P_contact_envelope dt, the stator's work along the envelope's own rate (0 instantaneous). Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="E_t" valueReference="119" causality="output" variability="continuous" initial="exact" description="E_t = integral of p_t dt: tangential work of the contact (12). Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="E_n" valueReference="120" causality="output" variability="continuous" initial="exact" description="E_n = integral of p_n dt: normal work of the contact (11). Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="E_m" valueReference="121" causality="output" variability="continuous" initial="exact" description="E_m = integral of P_m dt: mechanical work of the contact on the rotor; E_t - E_m = friction loss. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="E_load" valueReference="122" causality="output" variability="continuous" initial="exact" description="E_load = integral of P_load dt: work delivered to the load. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="E_axial" valueReference="123" causality="output" variability="continuous" initial="exact" description="E_axial = integral of P_axial dt: work of the axial contact force on the rotor. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="E_axial_damping" valueReference="124" causality="output" variability="continuous" initial="exact" description="E_axial_damping = integral of P_axial_damping dt: axial damping loss. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="E_preload" valueReference="125" causality="output" variability="continuous" initial="exact" description="E_preload = integral of P_preload dt: work against the preload. Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="E_retune" valueReference="126" causality="output" variability="continuous" initial="exact" description="E_retune = the jumps of E_stator at communication points where f_s (envelope) or k_drift (both formulations) changed (0 instantaneous at a constant k_drift). Co-Simulation: quadratures of the solver's steps; Model Exchange: not integrated, stays at 0. The ledger: E_in + E_retune = E_copper + E_dielectric + E_damping + (E_t - E_m) + E_load + E_axial_damping + E_preload + (E_contact_envelope + E_n - E_axial) + E_stored - E_stored(0)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="u_sensor" valueReference="127" causality="output" variability="continuous" description="u_sensor = sensor_gain w1: the sensor electrode's voltage (instantaneous; envelope: sensor_gain Im{W1 exp(j theta)})">
      <Real unit="V"/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="u_sensor_hat" valueReference="128" causality="output" variability="continuous" description="u_sensor_hat = sensor_gain w1_hat: the sensor voltage's amplitude (envelope: sensor_gain |W1|; instantaneous: from the quadrature estimate of w1_hat)">
      <Real unit="V"/></ScalarVariable>
    <!-- 130 --><ScalarVariable name="phi_i1" valueReference="129" causality="output" variability="continuous" description="phi_i1 = arg I1 - arg U1 in (-pi, pi]: phase of phase 1's current against its terminal voltage u1 (positive: the current leads, capacitive), for frequency tracking; envelope: from the phasors; instantaneous: from the quadrature estimates of i1 and u1 (their fundamental for a sinusoid, the square wave's harmonics ripple in it); 0 at zero current">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 131 --><ScalarVariable name="phi_i2" valueReference="130" causality="output" variability="continuous" description="phi_i2 = arg I2 - arg U2 in (-pi, pi]: phase of phase 2's current against its terminal voltage u2, as phi_i1">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- The compliant contact layer (docs/contact-model.md section 11), as USMContact's -->
    <!-- 132 --><ScalarVariable name="contact_law" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Contact law, one of two items (any other value is refused with fmi2Error): 1 = rigid: tangentially rigid layer, the paper's equations (6)-(12), sliding wherever v_h differs from v_R; 2 = compliant: tangentially compliant layer of stiffness cT_k, sticking while the tangential stress stays below mu p (docs/contact-model.md section 11), the contact period-averaged as USMContact's contact_mode = 2 computes it; needs formulation = 2 (envelope), otherwise fmi2Error at the end of initialisation (formulation 1 drives the contact by the modal motion, as USMContact's excitation = 2, which the compliant law refuses); not from rest either (w_hat = 0: the compliant law refuses an absent or standing wave, fmi2Error at the end of initialisation): start from a running stator's env_* states">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 133 --><ScalarVariable name="cT_k" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="c_T/k: tangential stiffness of the contact layer, defined as cN_k is (c_T = cT_k k per metre of arc and of tangential deflection u, stress on the rotor tau = c_T u); contact_law = 2 only; default 0.3 cN_k (a thin isotropic layer with Poisson ratio 0.3 bonded on both faces), assumed (not in the paper)">
      <Real unit="N/m" displayUnit="N/mm" min="1e4" max="1e12" start="2.685e6"/></ScalarVariable>
    <!-- 134 --><ScalarVariable name="stick_fraction" valueReference="133" causality="local" variability="continuous" description="Share of the contact length where the layer sticks to the stator (contact_law = 2: the period average of the stick length over that of the contact length, as USMContact's stick_fraction in contact_mode = 2); 0 with contact_law = 1, whose rigid layer slides everywhere but at isolated points. The friction loss is P_friction = p_t - P_m under both laws (USMContact's P_fric: the layer's elastic energy is constant in the period average)">
      <Real unit="1"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="72" dependencies="72"/>
      <Unknown index="78" dependencies="78"/>
      <Unknown index="80" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="81" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="82" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="83" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="84" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="85" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="86" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="87" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="88" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="89" dependencies="31 32 33 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="90" dependencies="31 32 33 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="91" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="92" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="93" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="94" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="95" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="96" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="97" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="98" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="99" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="100" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="101" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="102" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="103" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="104" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="105" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="106" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="107" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="108" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="109" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="110" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="111" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="112" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="113" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="129" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="130" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="131" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
    </Outputs>
    <Derivatives>
      <Unknown index="39" dependencies="32"/>
      <Unknown index="41" dependencies="31 32 33 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="43" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="45" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="47" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="49" dependencies="31 32 33 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="51" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="53" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="55" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="57" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="59" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="61" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="63" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="65" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="67" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="69" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="71" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="73" dependencies="74"/>
      <Unknown index="75" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="77" dependencies="31 32 33 34 35 36 37 38 40 42 44 46 48 50 52 54 56 58 60 62 64 66 68 70 72 74 76 78"/>
      <Unknown index="79" dependencies="76"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="67"/>
      <Unknown index="69"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="77"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
