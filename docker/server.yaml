# c2g serve configuration (docs/service.md lists every key). Flags override these values.
server:
  id: ""                 # "" = <hostname>-<pid>
  workers: 0             # planning threads, 0 = max(2, cores)
  load_workers: 1        # workspace loads run apart from warm queries
  cache_mb: 1024         # bound of the per-workspace cache
  allow_paths: true      # loads may name a file the server can read
  default_planner: astar
  default_timeout_s: 5
  status_period_s: 1
  log_level: info
dds:
  localhost_only: true   # loopback only; set false (or give profile_file) for a real network
  profile_file: ""       # Fast DDS XML profile, e.g. /etc/c2g/fastdds_discovery_client.xml
