"""drillwave.io"""
