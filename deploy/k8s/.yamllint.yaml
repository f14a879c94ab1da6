# yamllint configuration of deploy/k8s (tests/test_k8s.py runs it; every problem fails).
extends: default
rules:
  line-length:
    max: 120
  document-start: disable
  truthy:
    check-keys: false
