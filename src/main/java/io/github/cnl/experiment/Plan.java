package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * What a run is to do: a grid of a study, its seed plan and the part of it this process takes. Its
 * {@link #record()} is what an output directory keeps in {@link PlanFile#NAME}, so that resume and
 * merge can refuse rows of another plan.
 *
 * @param grid the grid
 * @param seeds the base seed and the episodes per cell
 * @param shard the part to run, {@link ShardSpec#WHOLE} for all
 */
public record Plan(Grid grid, SeedPlan seeds, ShardSpec shard) {

    /** The record key of the study's name. */
    public static final String STUDY = "study";
    /** The record key of the seed rule's version. */
    public static final String SEED_RULE = "seed_rule";
    /** The record key of the base seed. */
    public static final String SEED = "seed";
    /** The record key of the episodes per cell. */
    public static final String EPISODES = "episodes";
    /** The record key of the shard. */
    public static final String SHARD = "shard";

    /**
     * Checks that nothing is missing and that the plan holds at most {@link #MAX_EPISODES}
     * episodes.
     *
     * @param grid the grid
     * @param seeds the base seed and the episodes per cell
     * @param shard the part to run, {@link ShardSpec#WHOLE} for all
     * @throws IllegalArgumentException if it would hold more than {@link #MAX_EPISODES} episodes
     */
    public Plan {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(seeds, "seeds");
        Objects.requireNonNull(shard, "shard");
        long episodes = (long) grid.cells().size() * seeds.episodes();
        if (episodes > MAX_EPISODES) {
            throw new IllegalArgumentException("--episodes " + seeds.episodes() + " over " + grid.cells().size()
                    + " cells makes " + episodes + " episodes, more than the " + MAX_EPISODES
                    + " a plan may hold (each is planned in memory): ask for fewer");
        }
    }

    /** The most episodes a plan may hold, its cells times its episodes: each is planned in memory. */
    public static final int MAX_EPISODES = 1_000_000;

    /** {@return the study's schema} */
    public Schema schema() {
        return grid.schema();
    }

    /** {@return every episode of the whole plan, sorted by cell then episode} */
    public List<PlannedEpisode> allEpisodes() {
        return seeds.episodes(grid.cells());
    }

    /** {@return this shard's episodes, sorted by cell then episode} */
    public List<PlannedEpisode> episodes() {
        return shard.select(allEpisodes());
    }

    /**
     * {@return this plan with it}
     *
     * @param episodes another number of episodes per cell
     */
    public Plan withEpisodes(int episodes) {
        return new Plan(grid, new SeedPlan(seeds.baseSeed(), episodes), shard);
    }

    /**
     * {@return this plan with it}
     *
     * @param part another part
     */
    public Plan withShard(ShardSpec part) {
        return new Plan(grid, seeds, part);
    }

    /**
     * The plan as key-value pairs: the study, the seed rule, the base seed, the episodes, the shard,
     * then every axis (columns, then settings) with its values' canonical texts.
     *
     * @return the pairs, in that order
     */
    public Map<String, String> record() {
        Map<String, String> r = new LinkedHashMap<>();
        r.put(STUDY, schema().name());
        r.put(SEED_RULE, Integer.toString(SeedPlan.RULE));
        r.put(SEED, Long.toString(seeds.baseSeed()));
        r.put(EPISODES, Integer.toString(seeds.episodes()));
        r.put(SHARD, shard.toString());
        for (Axis<?> axis : schema().axes()) {
            r.put(axis.name(), grid.text(axis));
        }
        return r;
    }

    /**
     * Where two plans differ.
     *
     * @param key the record key, e.g. {@code precision}
     * @param mine this plan's text
     * @param theirs the other plan's text
     */
    public record Difference(String key, String mine, String theirs) {

        /**
         * {@return e.g. {@code --precision 0.01,0.03 (not 0.03)}}
         *
         * @param schema the plans' schema, to name an axis by its option
         */
        public String describe(Schema schema) {
            String name = key;
            for (Axis<?> axis : schema.axes()) {
                if (axis.name().equals(key)) {
                    name = axis.option();
                }
            }
            if (key.equals(SEED) || key.equals(SHARD) || key.equals(EPISODES)) {
                name = "--" + key;
            }
            return name + " " + mine + " (not " + theirs + ")";
        }
    }

    /**
     * The first difference between two plans' records, keys in {@code ignored} aside.
     *
     * @param other another plan
     * @param ignored keys not compared
     * @return the first key that differs, or null if none does
     */
    public Difference difference(Plan other, Set<String> ignored) {
        Map<String, String> a = record();
        Map<String, String> b = other.record();
        List<String> keys = new ArrayList<>(a.keySet());
        b.keySet().stream().filter(k -> !a.containsKey(k)).forEach(keys::add);
        for (String k : keys) {
            if (!ignored.contains(k) && !Objects.equals(a.get(k), b.get(k))) {
                return new Difference(k, a.get(k), b.get(k));
            }
        }
        return null;
    }

    /**
     * Reads a row of this plan's rows file: the column values, the episode, the seed and the
     * metrics; the settings come from the row's provenance columns, the others from the plan; a
     * derived provenance column must be the one its cell gives.
     *
     * @param line the line, without its terminator
     * @return the row
     * @throws IllegalArgumentException if the line does not have the header's fields or a field is
     *         malformed
     */
    public Row parseRow(String line) {
        Schema schema = schema();
        String[] f = line.split(",", -1);
        int columns = schema.columns().size();
        if (f.length != schema.header().size()) {
            throw new IllegalArgumentException("expected " + schema.header().size() + " fields, got " + f.length);
        }
        List<Object> values = new ArrayList<>();
        for (int i = 0; i < columns; i++) {
            values.add(schema.columns().get(i).parse(f[i]));
        }
        int after = columns + 2 + schema.metrics().size();
        for (Axis<?> setting : schema.settings()) {
            Object value = grid.values(setting).get(0);
            for (int i = 0; i < schema.provenance().size(); i++) {
                if (schema.provenance().get(i).setting() == setting) {
                    value = setting.parse(f[after + i]);
                }
            }
            values.add(value);
        }
        Cell cell = new Cell(schema, values);
        int episode = Csv.parseInt(f, columns, Schema.EPISODE);
        long seed = Csv.parseLong(f, columns + 1, Schema.SEED);
        List<Double> metrics = new ArrayList<>();
        for (int i = 0; i < schema.metrics().size(); i++) {
            metrics.add(schema.metrics().get(i).parse(f[columns + 2 + i]));
        }
        for (int i = 0; i < schema.provenance().size(); i++) {
            Provenance p = schema.provenance().get(i);
            if (p.setting() == null && !p.textOf(cell).equals(f[after + i])) {
                throw new IllegalArgumentException("column " + p.name() + " is '" + f[after + i] + "', its cell's is '"
                        + p.textOf(cell) + "'");
            }
        }
        return new Row(cell, episode, seed, metrics);
    }

    /**
     * Checks that a row belongs to this plan (its shard aside): its cell in the grid, its episode
     * below the episodes per cell and its seed the one the seed plan gives.
     *
     * @param row a row
     * @throws IllegalArgumentException saying what does not match
     */
    public void checkMember(Row row) {
        if (!grid.contains(row.cell())) {
            throw new IllegalArgumentException("its cell " + row.cell() + " is not in the plan's grid");
        }
        if (row.episode() >= seeds.episodes()) {
            throw new IllegalArgumentException("its episode " + row.episode() + " is beyond the plan's "
                    + seeds.episodes() + " episodes per cell");
        }
        long expected = seeds.seed(row.cell(), row.episode());
        if (row.seed() != expected) {
            throw new IllegalArgumentException("its seed " + row.seed() + " is not the plan's " + expected
                    + " (another --seed, or another seed rule)");
        }
    }
}
