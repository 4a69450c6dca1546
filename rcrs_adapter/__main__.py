import sys

from rcrs_adapter.cli import main

sys.exit(main())
