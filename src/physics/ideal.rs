//! Normalised ideal-wave results (13), (14) and F_Rz(q) (§8): the first oracle.
