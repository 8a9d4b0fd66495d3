"""The lowest layer above the errors: checks of user numbers and options (validate),
outputs written whole (files) and progress bars (progress)."""
