"""Suspension Attitude Service: steady-state bounce and pitch under braking and drive."""

__version__ = "1.0.0"
