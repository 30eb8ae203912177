# owned by the render work; placeholder until it lands
