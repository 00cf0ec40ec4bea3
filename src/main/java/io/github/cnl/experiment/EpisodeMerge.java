package io.github.cnl.experiment;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * Joins the {@code episodes.csv} files of a sweep's shards into one directory and writes its
 * {@code summary.csv}. Rows of the same experience with the same outcome are kept once (wall times
 * may differ: the first input's row is kept); rows of the same experience with different outcomes
 * (another seed or another learner) are refused. An {@code episodes.csv} already in the output
 * directory counts as the first input, so shards can be merged in as they arrive.
 */
public final class EpisodeMerge {

    /**
     * What a merge did.
     *
     * @param inputs the files read
     * @param rows the rows written
     * @param duplicates rows dropped as duplicates
     * @param episodesFile the merged episodes file
     * @param summaryFile its summary
     * @param summaries the summary by cell
     */
    public record Outcome(List<Path> inputs, int rows, int duplicates, Path episodesFile, Path summaryFile,
            List<CellSummary> summaries) {

        /**
         * Copies the lists.
         *
         * @param inputs the files read
         * @param rows the rows written
         * @param duplicates rows dropped as duplicates
         * @param episodesFile the merged episodes file
         * @param summaryFile its summary
         * @param summaries the summary by cell
         */
        public Outcome {
            inputs = List.copyOf(inputs);
            summaries = List.copyOf(summaries);
        }
    }

    private final Path outDir;
    private final List<Path> files;
    private final Map<ExperienceKey, EpisodeRow> rows;
    private final int duplicates;

    private EpisodeMerge(Path outDir, List<Path> files, Map<ExperienceKey, EpisodeRow> rows, int duplicates) {
        this.outDir = outDir;
        this.files = files;
        this.rows = rows;
        this.duplicates = duplicates;
    }

    /**
     * Reads and checks every input, writing nothing.
     *
     * @param outDir the output directory
     * @param inputs episodes files, or directories holding one
     * @return the merge, ready to write
     * @throws IOException if an input cannot be read
     * @throws IllegalArgumentException if there is no input, an input is missing or malformed, two
     *         inputs disagree on an experience, or the output directory is not writable
     */
    public static EpisodeMerge prepare(Path outDir, List<Path> inputs) throws IOException {
        Objects.requireNonNull(outDir, "outDir");
        if (inputs.isEmpty()) {
            throw new IllegalArgumentException("merge needs at least one input");
        }
        OutputDirectory.checkWritable(outDir, EpisodesCsv.FILE_NAME, SummaryCsv.FILE_NAME);
        Map<Path, Path> files = new LinkedHashMap<>();
        Path own = outDir.resolve(EpisodesCsv.FILE_NAME);
        if (Files.isRegularFile(own)) {
            files.put(own.toAbsolutePath().normalize(), own);
        }
        for (Path input : inputs) {
            Path file = Files.isDirectory(input) ? input.resolve(EpisodesCsv.FILE_NAME) : input;
            if (!Files.isRegularFile(file)) {
                throw new IllegalArgumentException("merge input " + input + " is neither an episodes file nor a"
                        + " directory holding " + EpisodesCsv.FILE_NAME);
            }
            files.putIfAbsent(file.toAbsolutePath().normalize(), file);
        }
        Map<ExperienceKey, EpisodeRow> rows = new TreeMap<>();
        Map<ExperienceKey, Path> origin = new TreeMap<>();
        int duplicates = 0;
        for (Path file : files.values()) {
            for (EpisodeRow row : EpisodesCsv.read(file).rows()) {
                EpisodeRow earlier = rows.putIfAbsent(row.key(), row);
                if (earlier == null) {
                    origin.put(row.key(), file);
                } else if (earlier.sameOutcome(row)) {
                    duplicates++;
                } else {
                    throw new IllegalArgumentException("conflicting rows for " + row.key() + ": "
                            + origin.get(row.key()) + " and " + file + " differ (" + difference(earlier, row)
                            + "); were they run with different seeds or learners?");
                }
            }
        }
        return new EpisodeMerge(outDir, List.copyOf(files.values()), rows, duplicates);
    }

    private static String difference(EpisodeRow a, EpisodeRow b) {
        String[] fa = a.toCsvLine().split(",", -1);
        String[] fb = b.toCsvLine().split(",", -1);
        for (int i = 0; i < fa.length - EpisodeRow.TIME_COLUMNS; i++) {
            if (!fa[i].equals(fb[i])) {
                return EpisodeRow.COLUMNS.get(i) + " " + fa[i] + " vs " + fb[i];
            }
        }
        return "no column";
    }

    /**
     * Writes the merged {@code episodes.csv} and its {@code summary.csv}.
     *
     * @return what was done
     * @throws IOException if a file cannot be written
     */
    public Outcome write() throws IOException {
        OutputDirectory.create(outDir);
        Path episodes = outDir.resolve(EpisodesCsv.FILE_NAME);
        EpisodesCsv.finalise(episodes, rows.values());
        List<CellSummary> summaries = CellSummary.byCell(new ArrayList<>(rows.values()));
        Path summary = outDir.resolve(SummaryCsv.FILE_NAME);
        SummaryCsv.write(summary, summaries);
        return new Outcome(files, rows.size(), duplicates, episodes, summary, summaries);
    }
}
