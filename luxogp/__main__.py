import sys

from luxogp.cli import main

sys.exit(main())
