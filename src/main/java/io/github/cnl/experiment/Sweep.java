package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * A sweep into an output directory, resumable: {@link #prepare(SweepSpec, Path, boolean)} checks
 * everything and reads the rows already there without writing anything; {@link #run} runs only the
 * experiences still missing, appending each row to {@code episodes.csv} as it finishes, then rewrites
 * that file sorted and writes {@code summary.csv} for the requested experiences.
 *
 * <p>Rows of other cells already in {@code episodes.csv} are kept; a row of a requested experience
 * whose seed differs from the plan's (another base seed) is refused before anything runs.
 */
public final class Sweep {

    /**
     * What a finished sweep did.
     *
     * @param requested experiences requested (in this shard)
     * @param reused of those, how many were already in the file
     * @param ran how many were run now
     * @param episodesFile the episodes file
     * @param summaryFile the summary file
     * @param summaries the summary of the requested experiences, by cell
     */
    public record Outcome(int requested, int reused, int ran, Path episodesFile, Path summaryFile,
            List<CellSummary> summaries) {

        /**
         * Copies the summaries.
         *
         * @param requested experiences requested (in this shard)
         * @param reused of those, how many were already in the file
         * @param ran how many were run now
         * @param episodesFile the episodes file
         * @param summaryFile the summary file
         * @param summaries the summary of the requested experiences, by cell
         */
        public Outcome {
            summaries = List.copyOf(summaries);
        }
    }

    private final Path dir;
    private final List<PlannedExperience> requested;
    private final EpisodesCsv.Contents existing;
    private final Map<ExperienceKey, EpisodeRow> rows;
    private final List<PlannedExperience> missing;

    private Sweep(Path dir, List<PlannedExperience> requested, EpisodesCsv.Contents existing) {
        this.dir = dir;
        this.requested = requested;
        this.existing = existing;
        this.rows = new TreeMap<>();
        for (EpisodeRow row : existing.rows()) {
            rows.put(row.key(), row);
        }
        List<PlannedExperience> todo = new ArrayList<>();
        for (PlannedExperience planned : requested) {
            EpisodeRow done = rows.get(planned.key());
            if (done == null) {
                todo.add(planned);
            } else if (done.seed() != planned.seed()) {
                throw new IllegalArgumentException(dir.resolve(EpisodesCsv.FILE_NAME) + " holds " + planned.key()
                        + " with seed " + done.seed() + " but this sweep's seed plan gives " + planned.seed()
                        + ": use the same --seed as before or another output directory");
            }
        }
        this.missing = List.copyOf(todo);
    }

    /**
     * Checks a sweep and reads what its directory already holds, writing nothing.
     *
     * @param spec what to run
     * @param dir the output directory, which need not exist
     * @param fresh true to ignore (and later replace) the rows already there
     * @return the prepared sweep
     * @throws IOException if the existing file cannot be read
     * @throws IllegalArgumentException if a parameter is rejected, the directory is not writable, the
     *         existing file is not an episodes file, or it disagrees with the seed plan
     */
    public static Sweep prepare(SweepSpec spec, Path dir, boolean fresh) throws IOException {
        Objects.requireNonNull(dir, "dir");
        List<PlannedExperience> requested = spec.experiences();
        OutputDirectory.checkWritable(dir, EpisodesCsv.FILE_NAME, SummaryCsv.FILE_NAME);
        EpisodesCsv.Contents existing = fresh ? EpisodesCsv.Contents.EMPTY
                : EpisodesCsv.read(dir.resolve(EpisodesCsv.FILE_NAME));
        return new Sweep(dir, requested, existing);
    }

    /** @return the requested experiences, sorted */
    public List<PlannedExperience> requested() {
        return requested;
    }

    /** @return the requested experiences not yet in the file, sorted */
    public List<PlannedExperience> missing() {
        return missing;
    }

    /**
     * Runs the missing experiences and writes both files.
     *
     * @param runner runs one experience
     * @param threads pool size
     * @param progress counts finished experiences
     * @return what was done
     * @throws IOException if a file cannot be written
     * @throws InterruptedException if interrupted while waiting for experiences
     * @throws ExperienceFailure if an experience fails (the rows finished before stay in the file)
     */
    public Outcome run(ExperienceRunner runner, int threads, Progress progress)
            throws IOException, InterruptedException {
        OutputDirectory.create(dir);
        Path episodes = dir.resolve(EpisodesCsv.FILE_NAME);
        Map<ExperienceKey, EpisodeRow> fresh = new LinkedHashMap<>();
        try (EpisodesCsv.Appender appender = EpisodesCsv.openAppender(episodes, existing)) {
            new SweepRunner(runner, threads).run(missing, row -> {
                appender.append(row);
                fresh.put(row.key(), row);
            }, progress);
        }
        rows.putAll(fresh);
        EpisodesCsv.finalise(episodes, rows.values());
        List<EpisodeRow> requestedRows = new ArrayList<>();
        for (PlannedExperience planned : requested) {
            requestedRows.add(rows.get(planned.key()));
        }
        List<CellSummary> summaries = CellSummary.byCell(requestedRows);
        Path summary = dir.resolve(SummaryCsv.FILE_NAME);
        SummaryCsv.write(summary, summaries);
        return new Outcome(requested.size(), requested.size() - missing.size(), fresh.size(), episodes, summary,
                summaries);
    }
}
