# args: reproduce --out /etc/hostname
# field: --out
