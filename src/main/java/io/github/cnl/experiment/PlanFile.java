package io.github.cnl.experiment;

import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;

/**
 * The file {@value #NAME} of an output directory: the {@linkplain Plan#record() record} of the plan
 * its rows were made with, one {@code key=value} per line after a comment. An axis missing from a
 * file (one added to the study after the file was written) reads as its default, which is the
 * value the rows were made with.
 */
public final class PlanFile {

    /** The file's name in an output directory. */
    public static final String NAME = "plan.txt";

    private PlanFile() {
    }

    /**
     * Writes the plan at once (temporary file, then rename).
     *
     * @param file the file
     * @param plan the plan
     * @throws IOException if it cannot be written
     */
    public static void write(Path file, Plan plan) throws IOException {
        StringBuilder b = new StringBuilder("# The plan of the rows in this directory, written by cnl;"
                + " resume and merge refuse rows of another plan.\n");
        plan.record().forEach((k, v) -> b.append(k).append('=').append(v).append('\n'));
        AtomicFile.writeString(file, b.toString());
    }

    /**
     * Reads a plan file.
     *
     * @param file the file
     * @param schemas the schema of a study name, or null if the name is unknown
     * @return the plan
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException naming the file and the line if it is malformed, names an
     *         unknown study or axis, or was written under another seed rule
     */
    public static Plan read(Path file, Function<String, Schema> schemas) throws IOException {
        Map<String, String> entries = new LinkedHashMap<>();
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        for (int n = 0; n < lines.size(); n++) {
            String line = lines.get(n);
            if (line.isBlank() || line.startsWith("#")) {
                continue;
            }
            int eq = line.indexOf('=');
            if (eq <= 0 || entries.putIfAbsent(line.substring(0, eq), line.substring(eq + 1)) != null) {
                throw new IllegalArgumentException(file + " line " + (n + 1) + " is not a new key=value: " + line);
            }
        }
        try {
            return plan(entries, schemas);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage(), e);
        }
    }

    /**
     * The study a plan file names, without reading the rest.
     *
     * @param file the file
     * @return the value of its {@code study} key
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException if it has no such key
     */
    public static String study(Path file) throws IOException {
        for (String line : Files.readAllLines(file, StandardCharsets.UTF_8)) {
            if (line.startsWith(Plan.STUDY + "=")) {
                return line.substring(Plan.STUDY.length() + 1);
            }
        }
        throw new IllegalArgumentException(file + ": missing key '" + Plan.STUDY + "'");
    }

    private static Plan plan(Map<String, String> entries, Function<String, Schema> schemas) {
        String study = required(entries, Plan.STUDY);
        Schema schema = schemas.apply(study);
        if (schema == null) {
            throw new IllegalArgumentException("unknown study '" + study + "'");
        }
        String rule = required(entries, Plan.SEED_RULE);
        if (!rule.equals(Integer.toString(SeedPlan.RULE))) {
            throw new IllegalArgumentException("its rows were seeded by rule " + rule + ", this cnl seeds by rule "
                    + SeedPlan.RULE + ": they cannot be resumed or merged, run them again elsewhere");
        }
        long seed = Csv.parseLong(new String[] {required(entries, Plan.SEED)}, 0, Plan.SEED);
        int episodes = Csv.parseInt(new String[] {required(entries, Plan.EPISODES)}, 0, Plan.EPISODES);
        ShardSpec shard = ShardSpec.parse(required(entries, Plan.SHARD));
        Grid.Builder grid = Grid.builder(schema);
        List<String> known = new ArrayList<>(List.of(Plan.STUDY, Plan.SEED_RULE, Plan.SEED, Plan.EPISODES,
                Plan.SHARD));
        for (Axis<?> axis : schema.axes()) {
            known.add(axis.name());
            String text = entries.get(axis.name());
            if (text != null) {
                values(grid, axis, text, schema.settings().contains(axis));
            }
        }
        for (String key : entries.keySet()) {
            if (!known.contains(key)) {
                throw new IllegalArgumentException("unknown key '" + key + "' for study " + study);
            }
        }
        return new Plan(grid.build(), new SeedPlan(seed, episodes), shard);
    }

    private static <T> void values(Grid.Builder grid, Axis<T> axis, String text, boolean setting) {
        List<T> values = new ArrayList<>();
        if (setting) {
            values.add(axis.parse(text));
        } else {
            for (String part : text.split(",", -1)) {
                values.add(axis.parse(part));
            }
        }
        grid.values(axis, values);
    }

    private static String required(Map<String, String> entries, String key) {
        String v = entries.get(key);
        if (v == null) {
            throw new IllegalArgumentException("missing key '" + key + "'");
        }
        return v;
    }
}
