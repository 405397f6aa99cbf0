import sys

from rayscope.core.commands import main

sys.exit(main())
