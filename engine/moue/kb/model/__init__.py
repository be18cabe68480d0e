"""The knowledge base's data models (pydantic), one module per kind of file, and the vocabularies and
phone-symbol rules they share."""
