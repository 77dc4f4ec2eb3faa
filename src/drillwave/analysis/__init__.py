"""drillwave.analysis"""
