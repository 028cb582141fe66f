aircraft: tricycle.yaml
runway: ../../runways/flat.yaml
speed: 60 kn
start_x: 100 m
duration: 0.5 s
tire_model: pneumatic
output: {rate: 200 Hz}
