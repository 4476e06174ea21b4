"""Figures of every result (the paper's Figs. 4-21 and bench overlays), drawn with matplotlib.

Each figure function takes result objects and a :class:`Stamp` and returns a matplotlib Figure;
the commands save them. Importing this package costs nothing; matplotlib loads on the first
figure.
"""
