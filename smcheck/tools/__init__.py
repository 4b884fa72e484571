"""Measurement and demonstration verbs: ``bench``, ``stress``, ``demo`` and their plots."""
