package io.github.cnl.studies;

import io.github.cnl.experiment.Measures;
import io.github.cnl.experiment.Metric;
import io.github.cnl.tasks.SampleSummary;
import io.github.cnl.tasks.chain.SolveRates;
import java.util.List;

/**
 * The goal-error columns that every study writes beside its mean, median and deviation: the 95th
 * percentile of the error (a share of the reach diameter 2L, every task), and for a task in metres
 * (a robot's chain) the shares of goals solved within 1 mm and 5 mm and the median and 95th
 * percentile of the distance in metres ({@link SolveRates}); the arms of equal segments, in length
 * units, leave these four empty.
 */
final class GoalErrorMetrics {

    /** The 95th percentile of the goal error, a share of 2L. */
    static final String P95_ERROR = "p95_error";
    /** The share of goals whose answer lands within 1 mm (a robot's chain only). */
    static final String SOLVED_1MM = "solved_1mm";
    /** The share of goals whose answer lands within 5 mm (a robot's chain only). */
    static final String SOLVED_5MM = "solved_5mm";
    /** The median distance from goal to landing, metres (a robot's chain only). */
    static final String MEDIAN_ERROR_M = "median_error_m";
    /** The 95th percentile of the distance from goal to landing, metres (a robot's chain only). */
    static final String P95_ERROR_M = "p95_error_m";

    /** The five metrics, in their columns' order. */
    static final List<Metric> METRICS = List.of(Metric.fraction(P95_ERROR), Metric.fraction(SOLVED_1MM).optionally(),
            Metric.fraction(SOLVED_5MM).optionally(), Metric.real(MEDIAN_ERROR_M).optionally(),
            Metric.real(P95_ERROR_M).optionally());

    private GoalErrorMetrics() {
    }

    /**
     * Puts the five values of an episode's goal errors.
     *
     * @param measures the measures being built
     * @param errors every goal's error, a share of the task's 2L (not modified)
     * @param metresPerShare the task's 2L in metres for a robot's chain, NaN for a task in length units
     * @return the builder
     */
    static Measures.Builder put(Measures.Builder measures, double[] errors, double metresPerShare) {
        measures.put(P95_ERROR, SampleSummary.of(errors).p95());
        if (Double.isNaN(metresPerShare)) {
            return unmeasured(measures);
        }
        double[] metres = new double[errors.length];
        for (int i = 0; i < errors.length; i++) {
            metres[i] = errors[i] * metresPerShare;
        }
        SolveRates rates = SolveRates.of(metres);
        return measures.put(SOLVED_1MM, rates.solved1mm()).put(SOLVED_5MM, rates.solved5mm())
                .put(MEDIAN_ERROR_M, rates.medianErrorM()).put(P95_ERROR_M, rates.p95ErrorM());
    }

    /**
     * Puts the 95th percentile known from a summary and leaves the four values in metres unmeasured.
     *
     * @param measures the measures being built
     * @param p95Error the 95th percentile of the goal error
     * @return the builder
     */
    static Measures.Builder put(Measures.Builder measures, double p95Error) {
        return unmeasured(measures.put(P95_ERROR, p95Error));
    }

    private static Measures.Builder unmeasured(Measures.Builder measures) {
        return measures.put(SOLVED_1MM, Double.NaN).put(SOLVED_5MM, Double.NaN).put(MEDIAN_ERROR_M, Double.NaN)
                .put(P95_ERROR_M, Double.NaN);
    }
}
