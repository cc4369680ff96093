"""Gymnasium views of relational environments (optional extra ``gym``)."""
