# owned by the app/studio work; placeholder until it lands
