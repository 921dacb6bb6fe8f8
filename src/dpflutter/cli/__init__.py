"""Command line: thin wrappers that parse, call the API and print. ``dpflutter --help``."""

from dpflutter.cli.app import main

__all__ = ["main"]
