"""GL state lives here: resources built from the plan, and the passes that draw with them."""
