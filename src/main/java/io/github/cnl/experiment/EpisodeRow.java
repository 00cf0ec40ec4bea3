package io.github.cnl.experiment;

import io.github.cnl.tasks.arm.ExperienceResult;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One line of {@code episodes.csv}: one learning experience's cell, episode, seed and results.
 * Errors are fractions of the reachable zone's diameter; numbers are written with
 * {@link Double#toString(double)} and {@link Long#toString(long)}, so that
 * {@code parse(row.toCsvLine()).equals(row)}.
 *
 * @param cell the configuration
 * @param episode the episode number within the cell, from 0
 * @param seed the experience's seed
 * @param meanError mean goal error
 * @param medianError median goal error
 * @param stdError standard deviation of the goal error over the exploitation cycles
 * @param contexts contexts alive at the end
 * @param endogenousKept endogenous situations kept
 * @param endogenousProposed endogenous situations proposed
 * @param meanNeighborhood mean neighbourhood size over the learning cycles
 * @param created contexts created
 * @param destroyed contexts destroyed
 * @param extensions range extensions
 * @param good good judgements (extensions not counted)
 * @param bad bad judgements
 * @param failedFits local model fits that failed
 * @param learningSeconds wall time of the learning cycles
 * @param exploitationSeconds wall time of the exploitation cycles
 */
public record EpisodeRow(GridCell cell, int episode, long seed, double meanError, double medianError,
        double stdError, int contexts, long endogenousKept, long endogenousProposed, double meanNeighborhood,
        long created, long destroyed, long extensions, long good, long bad, long failedFits,
        double learningSeconds, double exploitationSeconds) {

    /** The columns after the cell's, in order. */
    public static final List<String> RESULT_COLUMNS = List.of("episode", "seed", "mean_error", "median_error",
            "std_error", "contexts", "endogenous_kept", "endogenous_proposed", "mean_neighborhood", "created",
            "destroyed", "extensions", "good", "bad", "failed_fits", "learning_s", "exploitation_s");

    /** All columns of {@code episodes.csv}, in order. */
    public static final List<String> COLUMNS = concat(GridCell.COLUMNS, RESULT_COLUMNS);

    /** The header line of {@code episodes.csv}. */
    public static final String HEADER = String.join(",", COLUMNS);

    /** The number of trailing columns that hold wall times, which differ from run to run. */
    public static final int TIME_COLUMNS = 2;

    /**
     * Validates the row.
     *
     * @param cell the configuration
     * @param episode the episode number within the cell, from 0
     * @param seed the experience's seed
     * @param meanError mean goal error
     * @param medianError median goal error
     * @param stdError standard deviation of the goal error over the exploitation cycles
     * @param contexts contexts alive at the end
     * @param endogenousKept endogenous situations kept
     * @param endogenousProposed endogenous situations proposed
     * @param meanNeighborhood mean neighbourhood size over the learning cycles
     * @param created contexts created
     * @param destroyed contexts destroyed
     * @param extensions range extensions
     * @param good good judgements (extensions not counted)
     * @param bad bad judgements
     * @param failedFits local model fits that failed
     * @param learningSeconds wall time of the learning cycles
     * @param exploitationSeconds wall time of the exploitation cycles
     * @throws IllegalArgumentException if episode is negative
     */
    public EpisodeRow {
        Objects.requireNonNull(cell, "cell");
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
    }

    /**
     * The row of a finished experience.
     *
     * @param planned the experience as planned
     * @param r its result
     * @return the row
     */
    public static EpisodeRow of(PlannedExperience planned, ExperienceResult r) {
        return new EpisodeRow(planned.cell(), planned.episode(), planned.seed(), r.meanError(), r.medianError(),
                r.stdError(), r.contexts(), r.endogenousKept(), r.endogenousProposed(), r.meanNeighborhoodSize(),
                r.contextsCreated(), r.contextsDestroyed(), r.extensions(), r.goodPredictions(),
                r.badPredictions(), r.failedFits(), r.learningSeconds(), r.exploitationSeconds());
    }

    /** @return the cell and episode */
    public ExperienceKey key() {
        return new ExperienceKey(cell, episode);
    }

    /**
     * Whether two rows hold the same experience with the same outcome, wall times aside.
     *
     * @param other another row
     * @return true if every column but the two time columns is equal
     */
    public boolean sameOutcome(EpisodeRow other) {
        return withTimes(0, 0).equals(other.withTimes(0, 0));
    }

    private EpisodeRow withTimes(double learning, double exploitation) {
        return new EpisodeRow(cell, episode, seed, meanError, medianError, stdError, contexts, endogenousKept,
                endogenousProposed, meanNeighborhood, created, destroyed, extensions, good, bad, failedFits,
                learning, exploitation);
    }

    /** @return the CSV line, without a line terminator */
    public String toCsvLine() {
        List<String> f = new ArrayList<>(cell.csvFields());
        f.add(Integer.toString(episode));
        f.add(Long.toString(seed));
        f.add(Double.toString(meanError));
        f.add(Double.toString(medianError));
        f.add(Double.toString(stdError));
        f.add(Integer.toString(contexts));
        f.add(Long.toString(endogenousKept));
        f.add(Long.toString(endogenousProposed));
        f.add(Double.toString(meanNeighborhood));
        f.add(Long.toString(created));
        f.add(Long.toString(destroyed));
        f.add(Long.toString(extensions));
        f.add(Long.toString(good));
        f.add(Long.toString(bad));
        f.add(Long.toString(failedFits));
        f.add(Double.toString(learningSeconds));
        f.add(Double.toString(exploitationSeconds));
        return String.join(",", f);
    }

    /**
     * Reads a CSV line written by {@link #toCsvLine()}.
     *
     * @param line the line, without its terminator
     * @return the row
     * @throws IllegalArgumentException if the line does not have the 26 columns or a field is malformed
     */
    public static EpisodeRow parse(String line) {
        String[] f = line.split(",", -1);
        if (f.length != COLUMNS.size()) {
            throw new IllegalArgumentException("expected " + COLUMNS.size() + " fields, got " + f.length);
        }
        int i = GridCell.COLUMNS.size();
        return new EpisodeRow(GridCell.fromCsv(f, 0), Csv.parseInt(f, i, "episode"),
                Csv.parseLong(f, i + 1, "seed"), Csv.parseDouble(f, i + 2, "mean_error"),
                Csv.parseDouble(f, i + 3, "median_error"), Csv.parseDouble(f, i + 4, "std_error"),
                Csv.parseInt(f, i + 5, "contexts"), Csv.parseLong(f, i + 6, "endogenous_kept"),
                Csv.parseLong(f, i + 7, "endogenous_proposed"), Csv.parseDouble(f, i + 8, "mean_neighborhood"),
                Csv.parseLong(f, i + 9, "created"), Csv.parseLong(f, i + 10, "destroyed"),
                Csv.parseLong(f, i + 11, "extensions"), Csv.parseLong(f, i + 12, "good"),
                Csv.parseLong(f, i + 13, "bad"), Csv.parseLong(f, i + 14, "failed_fits"),
                Csv.parseDouble(f, i + 15, "learning_s"), Csv.parseDouble(f, i + 16, "exploitation_s"));
    }

    private static List<String> concat(List<String> a, List<String> b) {
        List<String> all = new ArrayList<>(a);
        all.addAll(b);
        return List.copyOf(all);
    }
}
