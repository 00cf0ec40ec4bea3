package io.github.cnl.experiment;

import io.github.cnl.tasks.arm.ExperienceParameters;
import io.github.cnl.tasks.arm.GoalSampling;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * One configuration of a sweep: every parameter of a learning experience but its seed.
 *
 * <p>Cells order numerically by their columns in the order of {@link #COLUMNS} (joints first,
 * goals last), which is the order of the rows of the CSV files. A cell's {@link #key()} is made of
 * its values only, so the seeds derived from it do not depend on where the cell sits in a grid.
 *
 * @param joints number of joints, at least 2 (a redundant arm)
 * @param armLength total arm length, finite and &gt; 0
 * @param precision precision range ρ, in (0, 1]
 * @param neighborhood neighbourhood multiplier k_N, finite and &gt;= 0 (0 = no cooperation)
 * @param errorMargin error margin ε, finite and &gt; 0
 * @param endogenousWeight weight of endogenous situations, in (0, 1)
 * @param train learning cycles, at least 1
 * @param exploit exploitation cycles, at least 1
 * @param goals how the exploitation goals are drawn
 */
public record GridCell(int joints, double armLength, double precision, double neighborhood,
        double errorMargin, double endogenousWeight, int train, int exploit, GoalSampling goals)
        implements Comparable<GridCell> {

    /** The cell's CSV columns, in order. */
    public static final List<String> COLUMNS = List.of("joints", "arm_length", "precision",
            "neighborhood", "error_margin", "endogenous_weight", "train", "exploit", "goals");

    private static final Comparator<GridCell> ORDER = Comparator.comparingInt(GridCell::joints)
            .thenComparingDouble(GridCell::armLength)
            .thenComparingDouble(GridCell::precision)
            .thenComparingDouble(GridCell::neighborhood)
            .thenComparingDouble(GridCell::errorMargin)
            .thenComparingDouble(GridCell::endogenousWeight)
            .thenComparingInt(GridCell::train)
            .thenComparingInt(GridCell::exploit)
            .thenComparing(GridCell::goals);

    /**
     * Validates the values.
     *
     * @param joints number of joints, at least 2 (a redundant arm)
     * @param armLength total arm length, finite and &gt; 0
     * @param precision precision range ρ, in (0, 1]
     * @param neighborhood neighbourhood multiplier k_N, finite and &gt;= 0 (0 = no cooperation)
     * @param errorMargin error margin ε, finite and &gt; 0
     * @param endogenousWeight weight of endogenous situations, in (0, 1)
     * @param train learning cycles, at least 1
     * @param exploit exploitation cycles, at least 1
     * @param goals how the exploitation goals are drawn
     * @throws IllegalArgumentException naming the first value out of its range
     */
    public GridCell {
        Objects.requireNonNull(goals, "goals");
        if (joints < 2) {
            throw new IllegalArgumentException("joints must be >= 2, got " + joints);
        }
        require(armLength > 0 && Double.isFinite(armLength), "arm length must be > 0", armLength);
        require(precision > 0 && precision <= 1, "precision must be in (0, 1]", precision);
        require(neighborhood >= 0 && Double.isFinite(neighborhood), "neighborhood must be >= 0", neighborhood);
        require(errorMargin > 0 && Double.isFinite(errorMargin), "error margin must be > 0", errorMargin);
        require(endogenousWeight > 0 && endogenousWeight < 1, "endogenous weight must be in (0, 1)",
                endogenousWeight);
        if (train < 1) {
            throw new IllegalArgumentException("train must be >= 1 learning cycle, got " + train);
        }
        if (exploit < 1) {
            throw new IllegalArgumentException("exploit must be >= 1 exploitation cycle, got " + exploit);
        }
        neighborhood += 0.0;
        armLength += 0.0;
    }

    private static void require(boolean ok, String rule, double value) {
        if (!ok) {
            throw new IllegalArgumentException(rule + ", got " + value);
        }
    }

    /**
     * The parameters of one learning experience of this cell.
     *
     * @param seed the experience's seed
     * @return the parameters (validated by the arm package too)
     * @throws IllegalArgumentException if the arm package rejects the configuration
     */
    public ExperienceParameters parameters(long seed) {
        return new ExperienceParameters(joints, armLength, precision, neighborhood, errorMargin,
                endogenousWeight, train, exploit, goals, seed);
    }

    /**
     * The cell's values as numbers for seed derivation: integers as they are, doubles by their bits,
     * goals by a fixed code, so that equal cells give equal keys wherever they come from.
     *
     * @return a new array of the nine values
     */
    public long[] key() {
        return new long[] {joints, Double.doubleToLongBits(armLength), Double.doubleToLongBits(precision),
            Double.doubleToLongBits(neighborhood), Double.doubleToLongBits(errorMargin),
            Double.doubleToLongBits(endogenousWeight), train, exploit, goalsCode(goals)};
    }

    private static long goalsCode(GoalSampling goals) {
        return switch (goals) {
            case AREA -> 0;
            case RADIUS -> 1;
        };
    }

    /** @return the cell's values as CSV fields, in the order of {@link #COLUMNS} */
    public List<String> csvFields() {
        return List.of(Integer.toString(joints), Double.toString(armLength), Double.toString(precision),
                Double.toString(neighborhood), Double.toString(errorMargin),
                Double.toString(endogenousWeight), Integer.toString(train), Integer.toString(exploit),
                goalsName(goals));
    }

    /**
     * Reads a cell from CSV fields in the order of {@link #COLUMNS}.
     *
     * @param fields the fields of a line
     * @param from the index of the {@code joints} field
     * @return the cell
     * @throws IllegalArgumentException if a field is not a number of its type or a value is out of range
     */
    public static GridCell fromCsv(String[] fields, int from) {
        if (fields.length < from + COLUMNS.size()) {
            throw new IllegalArgumentException("expected " + COLUMNS.size() + " cell fields from index "
                    + from + ", got " + Math.max(0, fields.length - from));
        }
        return new GridCell(Csv.parseInt(fields, from, "joints"), Csv.parseDouble(fields, from + 1, "arm_length"),
                Csv.parseDouble(fields, from + 2, "precision"), Csv.parseDouble(fields, from + 3, "neighborhood"),
                Csv.parseDouble(fields, from + 4, "error_margin"),
                Csv.parseDouble(fields, from + 5, "endogenous_weight"), Csv.parseInt(fields, from + 6, "train"),
                Csv.parseInt(fields, from + 7, "exploit"), parseGoals(fields[from + 8]));
    }

    /**
     * The CSV spelling of a goal sampling.
     *
     * @param goals the sampling
     * @return {@code area} or {@code radius}
     */
    public static String goalsName(GoalSampling goals) {
        return goals.name().toLowerCase(Locale.ROOT);
    }

    private static GoalSampling parseGoals(String field) {
        for (GoalSampling g : GoalSampling.values()) {
            if (goalsName(g).equals(field)) {
                return g;
            }
        }
        throw new IllegalArgumentException("goals must be area or radius, got '" + field + "'");
    }

    /** Numeric order of the columns, joints first. */
    @Override
    public int compareTo(GridCell other) {
        return ORDER.compare(this, other);
    }

    /** @return the cell as {@code joints=3 arm_length=50.0 ...}, for messages */
    @Override
    public String toString() {
        List<String> fields = csvFields();
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < COLUMNS.size(); i++) {
            b.append(i == 0 ? "" : " ").append(COLUMNS.get(i)).append('=').append(fields.get(i));
        }
        return b.toString();
    }
}
