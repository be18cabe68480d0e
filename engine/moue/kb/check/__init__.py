"""Cross-reference checks of a loaded KB (`moue validate`): names, phonemes, classes and tables that
refer to each other, with located errors."""
