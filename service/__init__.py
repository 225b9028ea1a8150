"""Suspension Attitude Service: steady-state bounce and pitch under braking and drive."""

__version__ = "1.2.0"
