"""Bearing thermohydrodynamics: films, thrust pads, ring conduction, heat paths."""
