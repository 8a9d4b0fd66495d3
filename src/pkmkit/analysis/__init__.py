"""Analyses built on the routes: tool deflection, loaded equilibrium, natural
frequencies and engineering indices of a stack of compliances."""
