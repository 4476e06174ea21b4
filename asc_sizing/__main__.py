from asc_sizing.cli import main

if __name__ == "__main__":
    main()
