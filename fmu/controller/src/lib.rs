//! BlindGraspController FMU: adapter over the blind-grasp control law.
