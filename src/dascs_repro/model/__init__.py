"""The plant and its kinematics: geometry and trajectories (``geometry``, ``trajectories``:
eqs. 26-43, numpy), statics (``statics``), inverse dynamics by hand (``inverse_dynamics``)
and the nominal one a controller feeds forward (``nominal_dynamics``), the Exudyn
multibody model (``plant``, its drives ``drives``), its linearisation in leg space
(``linearization``) and solver (``solver``), and the
sensors and actuators at its boundary (``sensors``, ``actuators``).

May import: nothing else of the package (the shared errors and atomic modules only).
"""
