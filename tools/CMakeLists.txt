# Command-line tools built into build/bin.
