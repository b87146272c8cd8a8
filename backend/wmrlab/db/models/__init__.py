"""The tables of wmrlab's database."""

from wmrlab.db.models.base import Base, utcnow
from wmrlab.db.models.benchmark import Benchmark, BenchmarkCell
from wmrlab.db.models.campaign import Campaign, CampaignMetrics, CampaignSample
from wmrlab.db.models.identification import Identification
from wmrlab.db.models.job import Job, JobEvent
from wmrlab.db.models.run import Run, RunDocument, RunSeries, RunTag, Scenario
from wmrlab.db.models.session import ApiSession, LoginCode
from wmrlab.db.models.token import ApiToken
from wmrlab.db.models.tuning import Tuning, TuningGeneration

__all__ = ["ApiSession", "ApiToken", "LoginCode", "Base", "utcnow", "Benchmark", "BenchmarkCell", "Campaign", "CampaignMetrics", "CampaignSample",
           "Identification", "Job", "JobEvent", "Run", "RunDocument", "RunSeries", "RunTag", "Scenario", "Tuning", "TuningGeneration"]
