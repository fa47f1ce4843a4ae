domain: d
operators:
  fetch:
    parameters: ?o ?p
    note: fetch the ?o
    stages:
      - name: closer
        note: drive closer to the ?o
        on_entry:
          - Approach(Object=?o)
        completion_event: Near
        failure_events: Far
        on_failure:
          - Stop()
        timeout: 90
      - on_entry:
          - Reach(Pose=?p)
        completion_condition: Holds(Object=?o)
        failure_conditions:
          - Jammed()
  wait:
    completion_event: Done
