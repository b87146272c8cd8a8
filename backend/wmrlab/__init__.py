"""wmrlab: simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots."""

__version__ = "0.1.0"

# Bumped whenever a change alters simulation results; part of every run's provenance hash.
MODEL_VERSION = "2"
