"""Reproduce the thesis's table 14 chi-squared test and the sample size of chapter 6."""

from pathlib import Path

from app.analysis import analyze, power_analysis

answers = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "thesis_responses.csv"
result = analyze(answers)
print(result.recognition.percent.round(0))
chi2 = result.chi2_thesis
print(f"thesis chi-squared {chi2.statistic:.2f}, df {chi2.df}, critical {chi2.critical:.3f}")
print("observations needed:", power_analysis().goodness_of_fit.observations)
