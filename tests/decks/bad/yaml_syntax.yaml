# expect: 6:1 YAML syntax
problem: bad-yaml
dimension: 1
end_time: 1 us
bodies: {bar: [
