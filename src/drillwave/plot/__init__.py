"""drillwave.plot"""
