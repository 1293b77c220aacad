//! η³-splines (G³, degree 7) and η⁴-splines (G⁴, degree 9).
