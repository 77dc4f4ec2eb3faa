"""drillwave.well"""
