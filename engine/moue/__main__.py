from moue.cli import main

raise SystemExit(main())
