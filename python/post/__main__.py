"""python -m post COMMAND ... (the same as bin/poly-post)."""
import sys

from .cli import main

sys.exit(main())
