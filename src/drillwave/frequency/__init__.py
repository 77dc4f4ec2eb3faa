"""drillwave.frequency"""
