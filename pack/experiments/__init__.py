"""The paper's experiments through the FMU, one module each, for pack/demo.py:

  speed_torque  (a) Figs. 3-5: speed, power, efficiency vs torque
  normalised    (b) Figs. 6-8: P_m/P_hat, eta and their product vs v
  startup       (c) start-up transients from rest
  claims        (d) the optimisations behind the paper's claims
  compliant     (e) beyond the paper: the compliant contact layer (contact_law = 2)
  report        the claims table (stdout, claims.txt/.csv/.md)
  common        what they share: the rated point, steady state, CSV, log
"""
