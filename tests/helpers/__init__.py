"""Helpers of the test suite: shared machines and poses, the hostile-input corpus, singular
poses, Hypothesis strategies, the imported models and the 50-digit reference."""
