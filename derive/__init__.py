"""SymPy derivation of the planar boom-stick-tool chain and its code generation.

Pipeline, one idea per module:
geometry (symbols, parameter layout) -> trig (derivative rules, identities)
-> kinematics (CoM, tool point, Jacobians) -> energy (T, V) -> terms
(D, h, C, G) -> attitude (g^S from R_B^W) -> emit (CasADi Functions, C).

Run ``python -m derive [OUTDIR]`` (or ``make derive``) to regenerate
``generated/``.  Only this package needs SymPy; ``slopesim`` does not.
"""
