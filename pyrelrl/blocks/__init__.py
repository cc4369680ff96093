"""Blocks World: stack N blocks into the one tower 1..N (knowledge in domains/blocks/)."""
