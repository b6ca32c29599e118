#!/usr/bin/env python3
"""Entry point used by the build: python3 generator/glgen.py --help."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glgen.cli import main  # noqa: E402

sys.exit(main())
