# args: reproduce --workers -1 --out out
# field: --workers
