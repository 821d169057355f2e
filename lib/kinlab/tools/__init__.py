"""Maintenance tools run by the Makefile (not used by the notebooks)."""
