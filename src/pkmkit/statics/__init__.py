"""Statics of a machine: the virtual-joint method (vjm), chain legs' Jacobians to K and C
(kinetostatics), and the result types every route returns (result)."""
