from cableops.cli import main

raise SystemExit(main())
