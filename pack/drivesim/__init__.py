"""The inverter-fed drive: USMStator (inverter + stator) and USMContact
(stator/rotor contact + rotor) coupled, run by three masters:

- system:     the two FMUs, their start values and connections per formulation
- cs_fmpy:    Co-Simulation through pack/fmus.py (Jacobi, Seidel or midpoint
              order; optionally the energy ledger with the port's mismatch withheld)
- cs_libcosim: Co-Simulation in libcosim from pack/osp/<formulation>/OspSystemStructure.xml
              (osp.py writes them) or from the SSP archive target/ssp/TwoFmuDrive.ssp (ssp.py)
- me_ref:     both in Model Exchange, one stiff solver (scipy solve_ivp)
- energy:     the energy chain: from the FMPy master's ledger (both FMUs'
              integrated outputs, booked per step), recorded signals
              or the ME quadratures
"""
