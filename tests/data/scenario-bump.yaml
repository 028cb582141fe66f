aircraft: tricycle.yaml
runway: ../../runways/bump-6x3in.yaml
speed: 60 kn
start_x: 90 m
duration: 1.2 s
tire_model: pneumatic
output: {rate: 500 Hz}
