-- wrk script: POSTs the file named by BODY_FILE (if set) as JSON, and prints one machine-readable
-- line at the end: RESULT <name> <requests> <requests/s> <p50 ms> <p99 ms> <errors> <non-2xx>
local body_file = os.getenv("BODY_FILE")
if body_file and body_file ~= "" then
  local f = assert(io.open(body_file, "rb"))
  wrk.method = "POST"
  wrk.body = f:read("*a")
  f:close()
  wrk.headers["Content-Type"] = "application/json"
end
local token = os.getenv("AUTH_TOKEN")
if token and token ~= "" then
  wrk.headers["Authorization"] = "Bearer " .. token
end

function done(summary, latency, requests)
  local secs = summary.duration / 1e6
  local e = summary.errors
  local errors = e.connect + e.read + e.write + e.timeout
  io.write(string.format("RESULT %s %d %.1f %.3f %.3f %d %d\n",
    os.getenv("CASE") or "case", summary.requests, summary.requests / secs,
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, errors, e.status))
end
