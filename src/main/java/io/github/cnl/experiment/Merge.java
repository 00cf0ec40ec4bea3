package io.github.cnl.experiment;

import java.io.Closeable;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;
import java.util.function.Function;

/**
 * Joins the rows of a plan's shards into one directory and writes the study's outputs. Every input
 * is an output directory (or its rows file) with its {@link PlanFile}: the inputs must be of one
 * plan (their shard and number of episodes aside), and a rows file an interrupted run left with a
 * torn last row is refused, so that no row is lost silently. Rows of the same episode with the
 * same outcome are kept once (the first input's, wall times may differ); with different outcomes
 * they are refused. What the output directory already holds counts as the first input, so shards
 * can be merged in as they arrive. An input directory is read under a shared lock ({@link
 * DirectoryLock#shared}): one that a running sweep holds is refused, and so is an output directory
 * that is neither new, empty nor a cnl output ({@link StudyDirectory}).
 */
public final class Merge implements Closeable {

    /**
     * What a merge did.
     *
     * @param inputs the rows files read
     * @param rows the rows written
     * @param duplicates rows dropped as duplicates
     * @param planned the episodes of the whole plan
     * @param rowsFile the merged rows file
     * @param outputs the other files written
     * @param all the rows written, sorted
     */
    public record Outcome(List<Path> inputs, int rows, int duplicates, int planned, Path rowsFile,
            List<Path> outputs, List<Row> all) {

        /**
         * Copies the lists.
         *
         * @param inputs the rows files read
         * @param rows the rows written
         * @param duplicates rows dropped as duplicates
         * @param planned the episodes of the whole plan
         * @param rowsFile the merged rows file
         * @param outputs the other files written
         * @param all the rows written, sorted
         */
        public Outcome {
            inputs = List.copyOf(inputs);
            outputs = List.copyOf(outputs);
            all = List.copyOf(all);
        }
    }

    private final Study study;
    private final Plan plan;
    private final Path outDir;
    private final DirectoryLock lock;
    private final List<Path> files;
    private final Map<EpisodeKey, Row> rows;
    private final int duplicates;

    private Merge(Study study, Plan plan, Path outDir, DirectoryLock lock, List<Path> files,
            Map<EpisodeKey, Row> rows, int duplicates) {
        this.study = study;
        this.plan = plan;
        this.outDir = outDir;
        this.lock = lock;
        this.files = files;
        this.rows = rows;
        this.duplicates = duplicates;
    }

    /** An input: its rows file and the plan beside it. */
    private record Input(Path rowsFile, Plan plan) {
    }

    /**
     * Reads and checks every input, and checks, creates and locks the output directory, writing
     * nothing else.
     *
     * @param studies the study of a name (as plan files give it), or null if unknown
     * @param outDir the output directory
     * @param paths output directories, or their rows files
     * @return the merge, ready to write; close it to release the output directory
     * @throws IOException if an input cannot be read
     * @throws IllegalArgumentException if there is no input, an input has no plan file, is of
     *         another plan, has a torn or damaged row, two inputs disagree on an episode, or the
     *         output directory is unusable or in use
     */
    public static Merge prepare(Function<String, Study> studies, Path outDir, List<Path> paths) throws IOException {
        Objects.requireNonNull(studies, "studies");
        Objects.requireNonNull(outDir, "outDir");
        if (paths.isEmpty()) {
            throw new IllegalArgumentException("merge needs at least one input");
        }
        Map<Path, Input> inputs = new LinkedHashMap<>();
        for (Path p : paths) {
            Input input = input(studies, p);
            inputs.putIfAbsent(input.rowsFile().toAbsolutePath().normalize(), input);
        }
        Input first = inputs.values().iterator().next();
        Study study = studies.apply(first.plan().schema().name());
        int episodes = 0;
        for (Input input : inputs.values()) {
            Plan.Difference d = first.plan().difference(input.plan(), Set.of(Plan.EPISODES, Plan.SHARD));
            if (d != null) {
                throw new IllegalArgumentException("merge inputs " + first.rowsFile() + " and " + input.rowsFile()
                        + " are of different plans (" + d.describe(first.plan().schema())
                        + "): only the shards of one plan can be merged");
            }
            episodes = Math.max(episodes, input.plan().seeds().episodes());
        }
        StudyDirectory.check(outDir, study.schema()); // before the lock file is made, again under the lock
        OutputDirectory out = OutputDirectory.prepare(outDir, study.fileNames());
        DirectoryLock lock = DirectoryLock.claim(out);
        List<DirectoryLock> reading = new ArrayList<>();
        try {
            StudyDirectory.check(outDir, study.schema());
            lockInputs(inputs.values(), outDir, reading);
            List<Input> all = new ArrayList<>();
            Path ownPlan = outDir.resolve(PlanFile.NAME);
            Path ownRows = outDir.resolve(study.schema().rowsFile());
            if (Files.exists(ownPlan) || Files.exists(ownRows)) {
                Input own = input(studies, outDir);
                Plan.Difference d = first.plan().difference(own.plan(), Set.of(Plan.EPISODES, Plan.SHARD));
                if (d != null) {
                    throw new IllegalArgumentException("the output " + outDir + " holds another plan ("
                            + d.describe(first.plan().schema()) + "): merge into another --out");
                }
                episodes = Math.max(episodes, own.plan().seeds().episodes());
                all.add(own);
                inputs.remove(own.rowsFile().toAbsolutePath().normalize());
            }
            all.addAll(inputs.values());
            Plan merged = first.plan().withEpisodes(episodes).withShard(ShardSpec.WHOLE);
            Map<EpisodeKey, Row> rows = new TreeMap<>();
            Map<EpisodeKey, Path> origin = new TreeMap<>();
            int duplicates = 0;
            List<Path> files = new ArrayList<>();
            for (Input input : all) {
                files.add(input.rowsFile());
                RowsCsv.Contents contents = RowsCsv.read(input.rowsFile(), input.plan());
                if (contents.tornLine() > 0) {
                    throw new IllegalArgumentException(input.rowsFile() + " ends with a row cut off by an interrupted"
                            + " run (line " + contents.tornLine() + "): resume that run before merging it");
                }
                for (Row row : contents.rows()) {
                    Row earlier = rows.putIfAbsent(row.key(), row);
                    if (earlier == null) {
                        origin.put(row.key(), input.rowsFile());
                    } else if (earlier.sameOutcome(row)) {
                        duplicates++;
                    } else {
                        throw new IllegalArgumentException("conflicting rows for " + row.key() + ": "
                                + origin.get(row.key()) + " and " + input.rowsFile() + " differ ("
                                + earlier.difference(row) + ")");
                    }
                }
            }
            return new Merge(study, merged, outDir, lock, List.copyOf(files), rows, duplicates);
        } catch (IOException | RuntimeException e) {
            lock.close();
            out.discardIfCreated();
            throw e;
        } finally {
            for (DirectoryLock l : reading) {
                l.close();
            }
        }
    }

    /**
     * Takes the shared lock of every input's directory but the output's, so that no running sweep
     * writes into a directory while it is read.
     */
    private static void lockInputs(Iterable<Input> inputs, Path outDir, List<DirectoryLock> held) throws IOException {
        Set<Path> dirs = new java.util.LinkedHashSet<>();
        for (Input input : inputs) {
            Path dir = input.rowsFile().toAbsolutePath().normalize().getParent();
            if (!OutputPaths.same(dir, outDir)) {
                dirs.add(dir);
            }
        }
        for (Path dir : dirs) {
            try {
                held.add(DirectoryLock.shared(dir));
            } catch (IllegalStateException e) {
                throw new IllegalArgumentException("merge input " + e.getMessage(), e);
            }
        }
    }

    private static Input input(Function<String, Study> studies, Path path) throws IOException {
        Path dir = Files.isDirectory(path) ? path : path.toAbsolutePath().getParent();
        Path planFile = dir.resolve(PlanFile.NAME);
        if (!Files.isRegularFile(planFile)) {
            throw new IllegalArgumentException("merge input " + path + " has no " + PlanFile.NAME
                    + (Files.exists(path) ? " beside its rows (an older cnl or another tool wrote them)" : ": no such"
                            + " directory or file") + ", so its rows cannot be checked");
        }
        String name = PlanFile.study(planFile);
        Study study = studies.apply(name);
        if (study == null) {
            throw new IllegalArgumentException(planFile + ": unknown study '" + name + "'");
        }
        Plan plan = PlanFile.read(planFile, n -> study.schema());
        Path rowsFile = Files.isDirectory(path) ? path.resolve(study.schema().rowsFile()) : path;
        if (!Files.isRegularFile(rowsFile)) {
            throw new IllegalArgumentException("merge input " + path + " holds no " + study.schema().rowsFile());
        }
        return new Input(rowsFile, plan);
    }

    /** {@return the merged plan: the inputs' plan, with the most episodes, whole} */
    public Plan plan() {
        return plan;
    }

    /**
     * Writes the merged plan, rows file and outputs.
     *
     * @return what was done
     * @throws IOException if a file cannot be written
     */
    public Outcome write() throws IOException {
        Schema schema = study.schema();
        PlanFile.write(outDir.resolve(PlanFile.NAME), plan);
        Path rowsFile = outDir.resolve(schema.rowsFile());
        List<Row> all = RowsCsv.sorted(rows.values());
        RowsCsv.finalise(rowsFile, schema, all);
        List<Path> outputs = new ArrayList<>();
        for (ResultWriter writer : study.outputs()) {
            Path file = outDir.resolve(writer.fileName());
            writer.write(schema, all, file);
            outputs.add(file);
        }
        return new Outcome(files, all.size(), duplicates, plan.allEpisodes().size(), rowsFile, outputs, all);
    }

    /** Releases the output directory. */
    @Override
    public void close() throws IOException {
        lock.close();
    }
}
