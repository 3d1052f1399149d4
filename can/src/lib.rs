//! Allegro Hand v4 CAN protocol, transports.
