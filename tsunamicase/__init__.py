"""tsunamicase: a case framework for tsunami-like bores and storm waves on coastal structures."""
__version__ = "0.1.0"
