"""drillwave.mechanics"""
