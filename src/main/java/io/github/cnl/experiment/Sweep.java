package io.github.cnl.experiment;

import java.io.Closeable;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;

/**
 * A plan of a study run into an output directory, resumable: the engine of {@code sweep},
 * {@code compare}, {@code reproduce} and {@code demo}. {@link #prepare} checks the directory,
 * creates it if needed, locks it ({@link DirectoryLock}) and reads what it holds, running nothing;
 * {@link #run} runs only the episodes still missing, appending each row to the rows file as it
 * finishes, then rewrites that file sorted and writes the study's outputs from all its rows.
 *
 * <p>What a directory may hold: the rows of one plan ({@link PlanFile}), or nothing
 * ({@link StudyDirectory}: a directory holding other files, or a symbolic link, is refused). Resuming,
 * or running afresh, with another
 * plan (another study, base seed, shard, or any other value of any axis) is refused before
 * anything runs; only the number of episodes may differ. With more episodes than before, the
 * missing ones run; with fewer, the rows beyond are kept and said so, and the outputs (the
 * summary) cover every row of the rows file, so that the two files always agree. A torn last row,
 * left by a killed run, is dropped and its episode runs again, and said so; a damaged row
 * anywhere else is refused with its line number.
 */
public final class Sweep implements Closeable {

    /**
     * What a finished run did.
     *
     * @param requested episodes requested (in this shard)
     * @param reused of those, how many were already in the file
     * @param ran how many were run now
     * @param rowsFile the rows file
     * @param outputs the other files written
     * @param rows every row of the rows file, sorted
     */
    public record Outcome(int requested, int reused, int ran, Path rowsFile, List<Path> outputs, List<Row> rows) {

        /**
         * Copies the lists.
         *
         * @param requested episodes requested (in this shard)
         * @param reused of those, how many were already in the file
         * @param ran how many were run now
         * @param rowsFile the rows file
         * @param outputs the other files written
         * @param rows every row of the rows file, sorted
         */
        public Outcome {
            outputs = List.copyOf(outputs);
            rows = List.copyOf(rows);
        }
    }

    private final Study study;
    private final Plan plan;
    private final Path dir;
    private final DirectoryLock lock;
    private final RowsCsv.Contents existing;
    private final Map<EpisodeKey, Row> rows = new TreeMap<>();
    private final List<PlannedEpisode> requested;
    private final List<PlannedEpisode> missing;
    private final List<String> notes;
    private boolean ran;

    private Sweep(Study study, Plan plan, Path dir, DirectoryLock lock, RowsCsv.Contents existing,
            List<PlannedEpisode> requested, List<String> notes) {
        this.study = study;
        this.plan = plan;
        this.dir = dir;
        this.lock = lock;
        this.existing = existing;
        existing.rows().forEach(r -> rows.put(r.key(), r));
        this.requested = requested;
        this.missing = requested.stream().filter(p -> !rows.containsKey(p.key())).toList();
        this.notes = List.copyOf(notes);
    }

    /**
     * Checks, creates and locks the directory and reads what it holds, running nothing.
     *
     * @param study the study
     * @param plan what to run
     * @param dir the output directory, which need not exist
     * @param fresh true to replace the rows the directory holds, which must be of this very plan
     *     (its number of episodes included)
     * @return the prepared run; close it to release the directory
     * @throws IOException if a file cannot be read
     * @throws IllegalArgumentException if the directory is unusable, in use by another run, holds
     *         another plan or damaged rows; nothing is then left created
     */
    public static Sweep prepare(Study study, Plan plan, Path dir, boolean fresh) throws IOException {
        Objects.requireNonNull(study, "study");
        Objects.requireNonNull(plan, "plan");
        Objects.requireNonNull(dir, "dir");
        if (!plan.schema().equals(study.schema())) {
            throw new IllegalArgumentException("the plan is of study " + plan.schema().name() + ", not "
                    + study.schema().name());
        }
        List<PlannedEpisode> requested = plan.episodes();
        requested.stream().map(PlannedEpisode::cell).distinct().forEach(study.function()::check);
        StudyDirectory.check(dir, study.schema()); // before the lock file is made, again under the lock
        OutputDirectory out = OutputDirectory.prepare(dir, study.fileNames());
        DirectoryLock lock = DirectoryLock.claim(out);
        try {
            List<String> notes = new ArrayList<>();
            Plan effective = plan;
            RowsCsv.Contents existing = RowsCsv.Contents.EMPTY;
            StudyDirectory.check(dir, study.schema());
            Plan recorded = recordedPlan(study, plan, dir, fresh);
            if (!fresh) {
                if (recorded != null) {
                    effective = plan.withEpisodes(Math.max(plan.seeds().episodes(), recorded.seeds().episodes()));
                    existing = RowsCsv.read(dir.resolve(study.schema().rowsFile()), recorded);
                }
                notes.addAll(notes(study, plan, dir, existing));
            }
            return new Sweep(study, effective, dir, lock, existing, requested, notes);
        } catch (IOException | RuntimeException e) {
            lock.close();
            out.discardIfCreated();
            throw e;
        }
    }

    private static Plan recordedPlan(Study study, Plan plan, Path dir, boolean fresh) throws IOException {
        Schema schema = study.schema();
        Path planFile = dir.resolve(PlanFile.NAME);
        if (!Files.exists(planFile)) {
            return null; // and the directory holds no rows (StudyDirectory)
        }
        String name = PlanFile.study(planFile);
        if (!name.equals(schema.name())) {
            throw new IllegalArgumentException(dir + " holds the rows of a " + name + " run, not of a " + schema.name()
                    + ": use another --out");
        }
        Plan recorded = PlanFile.read(planFile, n -> schema);
        Plan.Difference d = recorded.difference(plan, fresh ? Set.of() : Set.of(Plan.EPISODES));
        if (d != null) {
            throw new IllegalArgumentException(dir + " holds the rows of another plan, made with "
                    + d.describe(schema) + (fresh ? ": use another --out" : ": resume with the same options, or use"
                            + " another --out"));
        }
        return recorded;
    }

    private static List<String> notes(Study study, Plan plan, Path dir, RowsCsv.Contents existing) {
        List<String> notes = new ArrayList<>();
        Path rowsFile = dir.resolve(study.schema().rowsFile());
        if (existing.tornLine() > 0) {
            notes.add("repaired " + rowsFile + ": its last line (line " + existing.tornLine()
                    + ") was cut off by an interrupted run; it is dropped and its episode runs again");
        }
        int episodes = plan.seeds().episodes();
        long beyond = existing.rows().stream().filter(r -> r.episode() >= episodes).count();
        if (beyond > 0) {
            int most = existing.rows().stream().mapToInt(Row::episode).max().orElse(0) + 1;
            String which = most - 1 == episodes ? "episode " + episodes : "episodes " + episodes + " to " + (most - 1);
            notes.add("kept the " + beyond + " rows of " + which + " already in " + rowsFile + ", beyond --episodes "
                    + episodes + ": the outputs cover every row of the file");
        }
        return notes;
    }

    /** {@return the requested episodes, sorted} */
    public List<PlannedEpisode> requested() {
        return requested;
    }

    /** {@return the requested episodes not yet in the file, sorted} */
    public List<PlannedEpisode> missing() {
        return missing;
    }

    /** {@return what was repaired or kept, one sentence each, to tell the user} */
    public List<String> notes() {
        return notes;
    }

    /** {@return the plan recorded in the directory by {@link #run}: the requested one, with the most episodes} */
    public Plan plan() {
        return plan;
    }

    /**
     * Runs the missing episodes and writes every file; call once.
     *
     * @param threads pool size
     * @param progress counts finished episodes
     * @return what was done
     * @throws IOException if a file cannot be written
     * @throws InterruptedException if interrupted while waiting for episodes
     * @throws EpisodeFailure if an episode fails (the rows finished before stay in the file)
     * @throws IllegalStateException if called twice
     */
    public Outcome run(int threads, Progress progress) throws IOException, InterruptedException {
        if (ran) {
            throw new IllegalStateException("a prepared run runs once");
        }
        ran = true;
        Schema schema = study.schema();
        PlanFile.write(dir.resolve(PlanFile.NAME), plan);
        Path rowsFile = dir.resolve(schema.rowsFile());
        int before = rows.size();
        try (RowsCsv.Appender appender = RowsCsv.openAppender(rowsFile, schema, existing)) {
            new SweepRunner(study.function(), threads).run(missing, row -> {
                appender.append(row);
                rows.put(row.key(), row);
            }, progress);
        }
        List<Row> all = RowsCsv.sorted(rows.values());
        RowsCsv.finalise(rowsFile, schema, all);
        List<Path> outputs = new ArrayList<>();
        for (ResultWriter writer : study.outputs()) {
            Path file = dir.resolve(writer.fileName());
            writer.write(schema, all, file);
            outputs.add(file);
        }
        return new Outcome(requested.size(), requested.size() - missing.size(), rows.size() - before, rowsFile,
                outputs, all);
    }

    /** Releases the directory. */
    @Override
    public void close() throws IOException {
        lock.close();
    }
}
