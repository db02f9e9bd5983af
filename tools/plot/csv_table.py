"""The CSV files trainbridge writes: a header naming each column with its unit, then numbers."""
import numpy as np


def read(path):
    """The header's names and the numbers, one row per line."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
