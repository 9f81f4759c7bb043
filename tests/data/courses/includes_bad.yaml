course: bad_included.yaml
