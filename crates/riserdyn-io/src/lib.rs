//! Case files and results files for riserdyn.
