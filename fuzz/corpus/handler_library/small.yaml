operators:
  go:
    parameters: ?a ?b
    on_entry:
      - Go(To=?b)
    completion_event: Done
    timeout: 5
