# c2g serve configuration (docs/service.md lists every key). Flags override these values.
server:
  id: ""                 # "" = <hostname>-<pid>
  workers: 0             # planning threads, 0 = max(2, cores)
  load_workers: 1        # workspace loads run apart from warm queries
  cache_mb: 1024         # bound of the per-workspace cache
  allow_paths: false     # true: loads may name a file under one of path_roots instead of sending its bytes
  path_roots: []         # e.g. [/data/maps]; symlinks and '..' cannot leave them
  default_planner: astar
  default_timeout_s: 5
  status_period_s: 1
  log_level: info
dds:
  localhost_only: true   # loopback only; set false (or give profile_file) for a real network
  profile_file: ""       # Fast DDS XML profile, e.g. /etc/c2g/fastdds_discovery_client.xml
  security_dir: ""       # DDS Security identity folder (scripts/make_security.sh), e.g. /etc/c2g/security/server
