"""`python -m rayscope`: the same as the `rayscope` command."""
import sys

from rayscope.app.launch import main

sys.exit(main())
