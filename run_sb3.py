"""Placeholder until the training/replay issue lands: see README."""

import sys

if __name__ == "__main__":
    sys.exit("run_sb3.py is not implemented yet (tracked as an open issue)")
