import sys

from taems.cli import main

sys.exit(main())
