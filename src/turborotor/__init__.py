"""turborotor: THD and rotordynamics of turbocharger rotors on floating ring bearings."""

__version__ = "0.1.0"
