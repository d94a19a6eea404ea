"""The control laws and their contract: ``contract`` (what every controller is to the run:
step, the optional prepare with its MotionPlan, gains and schema), ``synchronization``
(the synchronization and cross-coupling errors, eqs. 6-8, 13-14), ``reference_model``
(eqs. 18-24), ``adaptive_law`` (eqs. 15, 25), ``controllers`` (SMRAC, DASCS, the PID),
``feedforward`` (the PID plus the nominal inverse dynamics) and ``registry`` (the
built-in types and the factory that builds a controller from its config entry).

May import: nothing else of the package (the shared errors and atomic modules only).
"""
