"""Reference reproduction of DASCS vs SMRAC on a 6-DOF Stewart platform.

Paper: "Decentralized Adaptive Control of Closed-Kinematic Chain Mechanism
Manipulators" (DASCS). The plant is an Exudyn redundant-coordinate multibody model.

The package is built in layers, each a subpackage that imports only the layers below it
(:data:`dascs_repro.pipeline.fingerprints.LAYERS`): ``model`` and ``control`` at the
bottom, then ``config``, ``run``, ``analysis``, ``outputs``, ``audit``, ``studies``,
``search`` and ``pipeline``; ``errors``, ``atomic`` and ``text`` serve every layer, and
``cli`` sits on top. Files, columns and units: ``docs/data-contracts.md``.
"""

__version__ = "0.1.0"
