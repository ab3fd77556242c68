# args: reproduce --workers 100000 --out out
# field: --workers
