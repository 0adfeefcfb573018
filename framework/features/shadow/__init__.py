"""A shadow map (04_bump's bump-vs-displacement scene: cast shadows change with a displacement, not with a bump):
a depth pass from a directional light before the surfaces, then each surface's lighting asks whether it lies
beyond the map's depth. Only a scene whose light has a `[lights.shadow]` table gets its define, piece and pass."""

from framework.features.shadow.unit import ShadowMap  # noqa: F401
