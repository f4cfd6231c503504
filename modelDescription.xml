<?xml version="1.0" encoding="UTF-8"?>
<!-- The single source of truth for USMContact's variables: build.rs reads this
     file and generates the value references, the variable table and the GUID
     check; a variable here without code (or code without a variable) fails
     the build. Value references are unique across all types and follow the
     order of the ScalarVariables. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="USMContact"
  guid="{3104ab10-09d2-4bbb-b661-94b4b0b1e73c}"
  description="Stator/rotor contact interface of a rotary travelling-wave ultrasonic motor (Maas, Ide, Grotstollen): elastic contact layer, Coulomb friction, general non-ideal wave; rotor dynamics (9), (10). Model Exchange with an explicit fixed-step solver: forward Euler is stable only for steps h below d_Z/k_c, the axial contact mode's limit (k_c = 2 n (c_N/k) k x0 = 4.3e8 N/m at F_N = 400 N with the defaults, eigenvalues -1.0e4 +- 6.5e4i 1/s: h below 4.65 us; below 3.2 us for any F_N, since k x0 is at most pi); above it the axial mode grows and the run ends at a wrong speed; the FMU then logs one warning in the category logExplicitStability once the states diverge."
  author="USMContact developers"
  version="0.1.0"
  generationTool="USMContact build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="USMContact"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="USMContact"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="2"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1e6"/>
      <DisplayUnit name="mm" factor="1e3"/>
    </Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1e3"/>
    </Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="1e-3"/>
    </Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="mJ" factor="1e3"/>
    </Unit>
    <Unit name="Hz"><BaseUnit s="-1"/>
      <DisplayUnit name="kHz" factor="1e-3"/>
    </Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
  </UnitDefinitions>

  <!-- The items of the selectors as structured data: each Enumeration type is
       named after the Integer parameter it enumerates (the parameter stays an
       Integer here, with min/max the items' range: libcosim drops FMI 2.0
       Enumeration variables, docs/importers.md). The FMI 3.0 description
       (pack/fmi3xml.py) makes these parameters Enumerations of these types. -->
  <TypeDefinitions>
    <SimpleType name="excitation" description="Excitation of the contact">
      <Enumeration>
        <Item name="sinusoidal" value="1" description="w1 = w1_hat sin(theta), w2 = w2_hat sin(theta + phi_m), on the carrier phase theta = theta(t0) + integral of 2 pi f_s dt"/>
        <Item name="modal_inputs" value="2" description="instantaneous modal motion w1, w2, w1_dot, w2_dot from an external stator model"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="contact_mode" description="Contact mode">
      <Enumeration>
        <Item name="instantaneous" value="1" description="closed-form contact at every instant, carrier ripple resolved"/>
        <Item name="period_averaged" value="2" description="contact averaged over one carrier period with w_R, omega_R frozen, for fast system-level runs (needs excitation = 1)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="contact_law" description="Contact law of the layer">
      <Enumeration>
        <Item name="rigid" value="1" description="tangentially rigid layer, the paper's equations (6)-(12): sliding wherever v_h differs from v_R"/>
        <Item name="compliant" value="2" description="tangentially compliant layer of stiffness cT_k with stick zones (docs/contact-model.md 11; needs excitation = 1, and the ideal wave with contact_mode = 1)"/>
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
    <Category name="logAll" description="Everything, including a message for every successful call; only when named in fmi2SetDebugLogging (loggingOn alone does not switch it on: per-call messages cost several times the call)"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="0.05" tolerance="1e-4"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time t">
      <Real unit="s"/></ScalarVariable>

    <!-- Parameters of Table I -->
    <!-- 2 --><ScalarVariable name="n" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="n: number of wavelengths (nodal diameters) on the contact circle, k = n/R_w (Table I)">
      <Real unit="1" min="1" max="100" start="11"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="a" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="a: distance of the stator surface from the neutral plane, v_h = -a dw/dx dot (Table I)">
      <Real unit="m" displayUnit="mm" min="1e-6" max="0.05" start="4.5e-3"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="cN_k" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="c_N/k: stiffness of the contact layer, p = c_N (w_hat cos kx - w_R) (6) (Table I: 8950 N/mm)">
      <Real unit="N/m" displayUnit="N/mm" min="1e4" max="1e10" start="8.95e6"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="R_w" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="R_w: mean radius of the contact area, v_R = omega_R R_w (Table I)">
      <Real unit="m" displayUnit="mm" min="1e-3" max="1" start="0.044"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="mu" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="mu: Coulomb friction coefficient, tau = mu p sgn(slip) (7) (Table I)">
      <Real unit="1" min="0" max="1" start="0.12"/></ScalarVariable>

    <!-- Parameters and an input the paper does not give (assumed, see docs/parameters.md) -->
    <!-- 7 --><ScalarVariable name="f_s" valueReference="6" causality="input" variability="continuous" description="f_s: feeding (carrier) frequency of the sinusoidal excitation, a continuous input (frequency-controlled drives, sweeps): the carrier phase theta integrates 2 pi f_s, so it stays continuous when f_s changes; start 45 kHz, assumed, inferred from the paper's P_m,max = 3.2 W (not in Table I)">
      <Real unit="Hz" displayUnit="kHz" min="1e3" max="1e6" start="45000"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="m_R" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="m_R: rotor mass in (9); assumed (not in Table I)">
      <Real unit="kg" min="1e-4" max="100" start="0.1"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="d_Z" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="d_Z: axial damping in (9), about 15 % of critical; assumed (not in Table I)">
      <Real unit="N.s/m" min="0" max="1e6" start="2000"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="J" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="J: inertia of rotor and load in (10); assumed rotor alone (not in Table I)">
      <Real unit="kg.m2" min="1e-10" max="10" start="1e-4"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="v_lock" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="v_lock: crest speed below which the self-locking treatment of a still stator acts (creep at most v_lock/R_w under a holding load up to mu F_N R_w); pure Coulomb above; assumed (not in the paper)">
      <Real unit="m/s" displayUnit="mm/s" min="1e-9" max="1e-2" start="1e-4"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="excitation" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Excitation, one of two items (any other value is refused with fmi2Error): 1 = sinusoidal: w1 = w1_hat sin(theta), w2 = w2_hat sin(theta + phi_m), on the carrier phase theta = theta(t0) + integral of 2 pi f_s dt; 2 = modal_inputs: instantaneous modal motion w1, w2, w1_dot, w2_dot from an external stator model">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="contact_mode" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Contact mode, one of two items (any other value is refused with fmi2Error): 1 = instantaneous: closed-form contact at every instant, carrier ripple resolved; 2 = period_averaged: contact averaged over one carrier period with w_R, omega_R frozen, for fast system-level runs (needs excitation = 1)">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="equilibrium_start" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Start at axial equilibrium: w_R with F_Rz = F_N for the initial excitation (period-averaged for a non-ideal wave), w_R_dot = 0; false: the states' start values">
      <Boolean start="true"/></ScalarVariable>

    <!-- Inputs -->
    <!-- 15 --><ScalarVariable name="F_N" valueReference="14" causality="input" variability="continuous" description="F_N: axial force applied to the rotor (disc spring), (9) (Table I: 400 N)">
      <Real unit="N" min="0" max="1e4" start="400"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="M_L" valueReference="15" causality="input" variability="continuous" description="M_L: load torque on the rotor, J domega_R/dt = M_R - M_L (10); same sign as M_R when it brakes">
      <Real unit="N.m" min="-1e4" max="1e4" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="w1_hat" valueReference="16" causality="input" variability="continuous" description="w1_hat: amplitude of the sine mode, w1 = w1_hat sin(theta), theta the carrier phase (excitation = 1; rated 0.98 um)">
      <Real unit="m" displayUnit="um" min="0" max="1e-4" start="0.98e-6"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="w2_hat" valueReference="17" causality="input" variability="continuous" description="w2_hat: amplitude of the cosine mode, w2 = w2_hat sin(theta + phi_m), theta the carrier phase (excitation = 1; rated 0.98 um)">
      <Real unit="m" displayUnit="um" min="0" max="1e-4" start="0.98e-6"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="phi_m" valueReference="18" causality="input" variability="continuous" description="phi_m: temporal phase of mode 2 against mode 1 (excitation = 1); +90 deg ideal wave, rotor turns negative; -90 deg turns positive">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="w1" valueReference="19" causality="input" variability="continuous" description="w1: modal amplitude of the sine mode (1) from a stator model (excitation = 2)">
      <Real unit="m" displayUnit="um" min="-1e-4" max="1e-4" start="0"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="w2" valueReference="20" causality="input" variability="continuous" description="w2: modal amplitude of the cosine mode (2) from a stator model (excitation = 2)">
      <Real unit="m" displayUnit="um" min="-1e-4" max="1e-4" start="0"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="w1_dot" valueReference="21" causality="input" variability="continuous" description="w1_dot: modal velocity of the sine mode from a stator model (excitation = 2)">
      <Real unit="m/s" displayUnit="mm/s" min="-1e3" max="1e3" start="0"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="w2_dot" valueReference="22" causality="input" variability="continuous" description="w2_dot: modal velocity of the cosine mode from a stator model (excitation = 2)">
      <Real unit="m/s" displayUnit="mm/s" min="-1e3" max="1e3" start="0"/></ScalarVariable>

    <!-- States and their derivatives -->
    <!-- 24 --><ScalarVariable name="w_R" valueReference="23" causality="local" variability="continuous" initial="approx" description="w_R: axial rotor position, separation of the undeformed contact layer from the stator surface at w = 0 (state of (9)); computed at initialisation when equilibrium_start">
      <Real unit="m" displayUnit="um" nominal="1e-6" start="0"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="der(w_R)" valueReference="24" causality="local" variability="continuous" description="dw_R/dt">
      <Real unit="m/s" derivative="24"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="w_R_dot" valueReference="25" causality="local" variability="continuous" initial="approx" description="w_R_dot: axial rotor velocity (state of (9)); 0 at initialisation when equilibrium_start. Nominal 0.06 m/s = w_R nominal times the axial contact mode (about 2 pi 10 kHz), so the solver weighs position and velocity errors of that mode alike">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.06" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="der(w_R_dot)" valueReference="26" causality="local" variability="continuous" description="d2w_R/dt2 = (F_Rz - F_N - d_Z w_R_dot)/m_R (9)">
      <Real unit="m/s2" derivative="26"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="omega_R" valueReference="27" causality="output" variability="continuous" initial="exact" description="omega_R: rotor angular velocity (state of (10)), v_R = omega_R R_w">
      <Real unit="rad/s" displayUnit="rpm" nominal="1" start="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="der(omega_R)" valueReference="28" causality="local" variability="continuous" description="domega_R/dt = (M_R - M_L)/J (10)">
      <Real unit="rad/s2" derivative="28"/></ScalarVariable>

    <!-- Outputs -->
    <!-- 30 --><ScalarVariable name="M_R" valueReference="29" causality="output" variability="continuous" description="M_R: driving torque of the contact on the rotor, R_w n integral of tau over the contact (8)">
      <Real unit="N.m"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="F_Rz" valueReference="30" causality="output" variability="continuous" description="F_Rz: axial contact force, n integral of p over the contact (9)">
      <Real unit="N"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="p_t" valueReference="31" causality="output" variability="continuous" description="p_t: tangential input power, n integral of v_h tau over the contact (12)">
      <Real unit="W"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="F_d1" valueReference="32" causality="output" variability="continuous" description="F_d1: modal reaction force of the contact on the sine mode (add to the stator's modal equation); F_d1 w1_dot + F_d2 w2_dot = -(p_n + p_t)">
      <Real unit="N"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="F_d2" valueReference="33" causality="output" variability="continuous" description="F_d2: modal reaction force of the contact on the cosine mode (add to the stator's modal equation)">
      <Real unit="N"/></ScalarVariable>

    <!-- Calculated diagnostics -->
    <!-- 35 --><ScalarVariable name="p_n" valueReference="34" causality="local" variability="continuous" description="p_n: normal input power, n integral of p times the vertical surface velocity (11); period average 0 at constant w_R">
      <Real unit="W"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="P_m" valueReference="35" causality="local" variability="continuous" description="P_m = M_R omega_R: mechanical output power of the contact">
      <Real unit="W"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="kx_0" valueReference="36" causality="local" variability="continuous" description="k x0: half contact length as wave phase, w_R = w_hat cos(k x0); 0 lifted off, pi full contact">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="kx_c" valueReference="37" causality="local" variability="continuous" description="k x_c (5): phase of the horizontal velocity wave against the displacement wave">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="d_sp" valueReference="38" causality="local" variability="continuous" description="d_sp (4): direction of the surface points, -1 or +1 (0 without vibration)">
      <Real unit="1"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="w_hat" valueReference="39" causality="local" variability="continuous" description="w_hat = sqrt(w1^2 + w2^2): travelling-wave amplitude (3)">
      <Real unit="m" displayUnit="um"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="v_h_hat" valueReference="40" causality="local" variability="continuous" description="v_h_hat = a k sqrt(w1_dot^2 + w2_dot^2): crest speed of the surface points (4)">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="speed_rpm" valueReference="41" causality="local" variability="continuous" description="rotor speed omega_R in revolutions per minute">
      <Real unit="1"/></ScalarVariable>

    <!-- Carrier phase (4th state) and the envelope interface -->
    <!-- 43 --><ScalarVariable name="theta" valueReference="42" causality="local" variability="continuous" initial="calculated" description="theta: carrier phase of the sinusoidal excitation, w1 = w1_hat sin(theta), w2 = w2_hat sin(theta + phi_m), theta(t) = theta(t0) + integral of 2 pi f_s dt; 2 pi f_s t0 at initialisation. A state in Model Exchange (the importer's solver carries it); in Co-Simulation the FMU integrates it (exactly for a held f_s or one with input derivatives) and reduces it modulo 2 pi at a communication point when f_s changes or follows derivatives, and every 2^20 rad">
      <Real unit="rad" nominal="6.283185307179586"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="der(theta)" valueReference="43" causality="local" variability="continuous" description="dtheta/dt = 2 pi f_s">
      <Real unit="rad/s" derivative="43"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="F_d1_sin" valueReference="44" causality="output" variability="continuous" description="Envelope of F_d1 (contact_mode = 2, or read in contact_mode = 1 with sinusoidal excitation): F_d1 = F_d1_sin sin(theta) + F_d1_cos cos(theta), fundamental over one carrier period at the current w_R, omega_R; 0 with excitation = 2">
      <Real unit="N"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="F_d1_cos" valueReference="45" causality="output" variability="continuous" description="Envelope of F_d1, the part along cos(theta), i.e. along the mode's velocity: 0.5 omega_s (w1_hat F_d1_cos + w2_hat F_d2_cos) = -mean(p_n + p_t)">
      <Real unit="N"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="F_d2_sin" valueReference="46" causality="output" variability="continuous" description="Envelope of F_d2 in mode 2's own phase theta2 = theta + phi_m: F_d2 = F_d2_sin sin(theta2) + F_d2_cos cos(theta2)">
      <Real unit="N"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="F_d2_cos" valueReference="47" causality="output" variability="continuous" description="Envelope of F_d2, the part along cos(theta + phi_m), along mode 2's velocity">
      <Real unit="N"/></ScalarVariable>

    <!-- Integrated energies (Co-Simulation) -->
    <!-- 49 --><ScalarVariable name="E_n" valueReference="48" causality="output" variability="continuous" initial="exact" description="E_n = integral of p_n dt since initialisation: work of the normal stress along the stator surface's vertical motion (11), taken up and returned by the contact layer. Co-Simulation: integrated in each doStep as quadrature components of the solver's Rosenbrock steps (the same stages, order 3, outside the error control), and over a held steady state as the held power times the step; Model Exchange: not integrated, stays at 0 (integrate the power)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="E_t" valueReference="49" causality="output" variability="continuous" initial="exact" description="E_t = integral of p_t dt since initialisation: tangential work (12) (integrated as E_n); E_n + E_t = the stator's work on the contact, -integral of (F_d1 w1_dot + F_d2 w2_dot) dt; E_t - E_m = friction loss">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="E_m" valueReference="50" causality="output" variability="continuous" initial="exact" description="E_m = integral of P_m dt = integral of M_R omega_R dt since initialisation: mechanical work of the contact on the rotor (integrated as E_n); E_m - E_load = change of (1/2) J omega_R^2">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="E_load" valueReference="51" causality="output" variability="continuous" initial="exact" description="E_load = integral of M_L omega_R dt since initialisation: work delivered to the load (integrated as E_n)">
      <Real unit="J" start="0"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="integrate_energies" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Co-Simulation integrates E_n, E_t, E_m, E_load (true: the contact's powers at every solver stage, 9-16 % more time per doStep with the instantaneous contact and the ripple resolved); false: they are not integrated and stay at 0, for long runs that need no energy balance">
      <Boolean start="true"/></ScalarVariable>

    <!-- The compliant contact layer (docs/contact-model.md section 11) -->
    <!-- 54 --><ScalarVariable name="contact_law" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Contact law, one of two items (any other value is refused with fmi2Error): 1 = rigid: tangentially rigid layer, the paper's equations (6)-(12), sliding wherever v_h differs from v_R; 2 = compliant: tangentially compliant layer of stiffness cT_k, sticking while the tangential stress stays below mu p (docs/contact-model.md section 11); needs excitation = 1; with contact_mode = 1 only the ideal wave (w1_hat = w2_hat, phi_m = +-90 deg), otherwise fmi2Error (the non-ideal instantaneous field costs milliseconds per evaluation: use contact_mode = 2)">
      <Integer min="1" max="2" start="1"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="cT_k" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="c_T/k: tangential stiffness of the contact layer, defined as cN_k is (c_T = cT_k k per metre of arc and of tangential deflection u, stress on the rotor tau = c_T u); contact_law = 2 only; default 0.3 cN_k (a thin isotropic layer with Poisson ratio 0.3 bonded on both faces), assumed (not in the paper)">
      <Real unit="N/m" displayUnit="N/mm" min="1e4" max="1e12" start="2.685e6"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="P_fric" valueReference="55" causality="local" variability="continuous" description="P_fric: friction loss in the contact, n integral of tau times the sliding velocity over the contact (at least 0); contact_law = 1: p_t - M_R omega_R exactly; contact_law = 2: p_t - M_R omega_R - dE/dt of the layer's elastic energy (E constant for the ideal wave and in contact_mode = 2, where P_fric = p_t - P_m)">
      <Real unit="W"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="stick_fraction" valueReference="56" causality="local" variability="continuous" description="Share of the contact length where the layer sticks to the stator (contact_law = 2; the period average of the stick length over that of the contact length in contact_mode = 2); 0 with contact_law = 1, whose rigid layer slides everywhere but at isolated points">
      <Real unit="1"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="28"/>
      <Unknown index="30" dependencies="7 17 18 19 20 21 22 23 24 28 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="7 17 18 19 20 21 24 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="7 17 18 19 20 21 22 23 24 28 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="7 17 18 19 20 21 22 23 24 28 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="7 17 18 19 20 21 22 23 24 28 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="7 17 18 19 20 21 22 23 24 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="7 17 18 19 20 21 22 23 24 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="7 17 18 19 20 21 22 23 24 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="7 17 18 19 20 21 22 23 24 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
    </Outputs>
    <!-- dependenciesKind: dw_R/dt = w_R_dot (the constant factor 1), dtheta/dt = 2 pi f_s
         (the constant factor 2 pi); in (9) F_N and
         w_R_dot enter with -1/m_R and -d_Z/m_R, in (10) M_L with -1/J: fixed
         parameters, which may still be set in Initialization Mode, so the factors are
         "fixed" (known before fmi2ExitInitializationMode), not "constant" (known before
         fmi2EnterInitializationMode); the contact forces are nonlinear: "dependent". -->
    <Derivatives>
      <Unknown index="25" dependencies="26" dependenciesKind="constant"/>
      <Unknown index="27" dependencies="7 15 17 18 19 20 21 24 26 43" dependenciesKind="dependent fixed dependent dependent dependent dependent dependent dependent fixed dependent"/>
      <Unknown index="29" dependencies="7 15 16 17 18 19 20 21 22 23 24 28 43" dependenciesKind="dependent dependent fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="7" dependenciesKind="constant"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
