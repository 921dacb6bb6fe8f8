"""``python -m dpflutter`` is the same as the ``dpflutter`` command."""

from dpflutter.cli import main

main()
