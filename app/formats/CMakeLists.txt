# owned by the app/formats work; placeholder until it lands
