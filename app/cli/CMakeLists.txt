# owned by the app/cli work; placeholder until it lands
