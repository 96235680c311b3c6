// Intentionally empty: libFuzzer provides main() for the nmea_fuzz target.
