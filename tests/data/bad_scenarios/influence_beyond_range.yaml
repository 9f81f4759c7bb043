# expect: avoidance 3
sensing: {range: 1.0}
avoidance: {enabled: true, firas: {influence: 1.5}}
