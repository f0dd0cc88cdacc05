"""Nonlinear transient of the rotor-ring system on fluid films."""
