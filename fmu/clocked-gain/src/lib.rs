//! Test fixture FMU exercising the FMI layer: clocked gain.
