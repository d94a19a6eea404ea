"""Reference reproduction of DASCS vs SMRAC on a 6-DOF Stewart platform.

Paper: "Decentralized Adaptive Control of Closed-Kinematic Chain Mechanism
Manipulators" (DASCS). The plant is an Exudyn redundant-coordinate multibody model.
"""

__version__ = "0.1.0"
