"""The drillstring: components (surface down to the bit) and the discretised :class:`Grid`."""
