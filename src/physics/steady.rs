//! Steady-state characteristics on the averaged model: speed, torque,
//! output power P_m and efficiency η_S/R (11).
