"""Property-based checks of the API against its own OpenAPI document (schemathesis).

Generated requests, valid and invalid by the schema, must never produce a 5xx, and every
response must match what the document declares (status, content type, body schema).
`positive_data_acceptance` (schema-valid requests must succeed) is left out: validity here
depends on relations a JSON Schema cannot state (face indices below the vertex count, two poses
of one size, exactly one of frames and times, an upload that parses), so a schema-valid
request is often rightly a 422.
"""

from __future__ import annotations

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.specs.openapi.checks import positive_data_acceptance

from app.main import create_app
from app.settings import Settings

APP = create_app(Settings(max_frames=64, max_vertices=2_000, max_joints=2_000))
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)


@schema.parametrize()
@settings(max_examples=50, deadline=None, suppress_health_check=list(HealthCheck))
def test_api_conforms_to_its_schema(case):
    case.call_and_validate(excluded_checks=[positive_data_acceptance])
