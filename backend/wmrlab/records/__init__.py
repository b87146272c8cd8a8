"""What is stored, as immutable records: a run, a tuning, a campaign, the job vocabulary, and the selection
that names stored runs. The storage layer (`wmrlab.db`) hands them out; the reports, the API and the notebook
read them. One type per concept, declared once, below all of them."""
