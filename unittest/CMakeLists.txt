# CSPH tests
