max_dt: 1e300
