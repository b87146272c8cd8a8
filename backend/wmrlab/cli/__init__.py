"""The `wmrlab` command line."""
