"""``python -m clothwild`` runs the command line."""

from clothwild.cli import run

run()
