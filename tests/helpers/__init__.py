"""Helpers the tests share (imported as ``tests.helpers.*``); benchmarks never import them."""
