package io.github.cnl.experiment;

import io.github.cnl.tasks.arm.GoalSampling;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.TreeSet;

/**
 * The values a sweep crosses: one list per parameter, whose Cartesian product is the grid's cells.
 * Built with {@link #builder()}, whose defaults are the paper's single values (3 joints, arm length
 * 50, ρ 0.03, k_N 0, ε 1, endogenous weight 0.1, 1000 learning and 200 exploitation cycles, goals
 * uniform over the area).
 *
 * @param joints joint counts
 * @param armLengths total arm lengths
 * @param precisions precision ranges ρ
 * @param neighborhoods neighbourhood multipliers k_N
 * @param errorMargins error margins ε
 * @param endogenousWeights endogenous weights
 * @param trains learning cycle counts
 * @param exploits exploitation cycle counts
 * @param goals goal samplings
 */
public record ParameterGrid(List<Integer> joints, List<Double> armLengths, List<Double> precisions,
        List<Double> neighborhoods, List<Double> errorMargins, List<Double> endogenousWeights,
        List<Integer> trains, List<Integer> exploits, List<GoalSampling> goals) {

    /**
     * Copies the lists and checks that none is empty and that the grid is not too large.
     *
     * @param joints joint counts
     * @param armLengths total arm lengths
     * @param precisions precision ranges ρ
     * @param neighborhoods neighbourhood multipliers k_N
     * @param errorMargins error margins ε
     * @param endogenousWeights endogenous weights
     * @param trains learning cycle counts
     * @param exploits exploitation cycle counts
     * @param goals goal samplings
     * @throws IllegalArgumentException if a list is empty or the grid exceeds {@link #MAX_CELLS}
     */
    public ParameterGrid {
        joints = copy(joints, "joints");
        armLengths = copy(armLengths, "arm lengths");
        precisions = copy(precisions, "precisions");
        neighborhoods = copy(neighborhoods, "neighborhoods");
        errorMargins = copy(errorMargins, "error margins");
        endogenousWeights = copy(endogenousWeights, "endogenous weights");
        trains = copy(trains, "trains");
        exploits = copy(exploits, "exploits");
        goals = copy(goals, "goals");
        double size = (double) joints.size() * armLengths.size() * precisions.size() * neighborhoods.size()
                * errorMargins.size() * endogenousWeights.size() * trains.size() * exploits.size() * goals.size();
        if (size > MAX_CELLS) {
            throw new IllegalArgumentException("a grid may hold at most " + MAX_CELLS + " cells, got "
                    + (long) size);
        }
    }

    /** The most cells a grid may hold: a guard against mistyped lists. */
    public static final int MAX_CELLS = 1_000_000;

    private static <T> List<T> copy(List<T> values, String name) {
        Objects.requireNonNull(values, name);
        if (values.isEmpty()) {
            throw new IllegalArgumentException(name + " must hold at least one value");
        }
        return List.copyOf(values);
    }

    /**
     * The paper's grid (§4): joints 2, 3, 6, 10, 20, 30; ρ 0.01 and 0.03; k_N 0, 2, ..., 16; ε 1;
     * endogenous weight 0.1; 1000 learning and 200 exploitation cycles; goals uniform over the area.
     *
     * @return the grid of 108 cells
     */
    public static ParameterGrid paper() {
        return builder().joints(List.of(2, 3, 6, 10, 20, 30)).precisions(List.of(0.01, 0.03))
                .neighborhoods(List.of(0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0)).build();
    }

    /**
     * Every cell, each value checked.
     *
     * @return the cells, sorted and distinct
     * @throws IllegalArgumentException naming the first value out of its range
     */
    public List<GridCell> cells() {
        TreeSet<GridCell> cells = new TreeSet<>();
        for (int j : joints) {
            for (double a : armLengths) {
                for (double p : precisions) {
                    for (double n : neighborhoods) {
                        for (double m : errorMargins) {
                            for (double w : endogenousWeights) {
                                for (int t : trains) {
                                    for (int x : exploits) {
                                        for (GoalSampling g : goals) {
                                            cells.add(new GridCell(j, a, p, n, m, w, t, x, g));
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        return List.copyOf(new ArrayList<>(cells));
    }

    /** @return a builder holding the paper's single values */
    public static Builder builder() {
        return new Builder();
    }

    /** Builds a {@link ParameterGrid}; every list starts as the paper's single value. */
    public static final class Builder {
        private List<Integer> joints = List.of(3);
        private List<Double> armLengths = List.of(50.0);
        private List<Double> precisions = List.of(0.03);
        private List<Double> neighborhoods = List.of(0.0);
        private List<Double> errorMargins = List.of(1.0);
        private List<Double> endogenousWeights = List.of(0.1);
        private List<Integer> trains = List.of(1000);
        private List<Integer> exploits = List.of(200);
        private List<GoalSampling> goals = List.of(GoalSampling.AREA);

        private Builder() {
        }

        /**
         * @param v joint counts, at least one
         * @return this builder
         */
        public Builder joints(List<Integer> v) {
            joints = copy(v, "joints");
            return this;
        }

        /**
         * @param v total arm lengths, at least one
         * @return this builder
         */
        public Builder armLengths(List<Double> v) {
            armLengths = copy(v, "arm lengths");
            return this;
        }

        /**
         * @param v precision ranges, at least one
         * @return this builder
         */
        public Builder precisions(List<Double> v) {
            precisions = copy(v, "precisions");
            return this;
        }

        /**
         * @param v neighbourhood multipliers, at least one
         * @return this builder
         */
        public Builder neighborhoods(List<Double> v) {
            neighborhoods = copy(v, "neighborhoods");
            return this;
        }

        /**
         * @param v error margins, at least one
         * @return this builder
         */
        public Builder errorMargins(List<Double> v) {
            errorMargins = copy(v, "error margins");
            return this;
        }

        /**
         * @param v endogenous weights, at least one
         * @return this builder
         */
        public Builder endogenousWeights(List<Double> v) {
            endogenousWeights = copy(v, "endogenous weights");
            return this;
        }

        /**
         * @param v learning cycle counts, at least one
         * @return this builder
         */
        public Builder trains(List<Integer> v) {
            trains = copy(v, "trains");
            return this;
        }

        /**
         * @param v exploitation cycle counts, at least one
         * @return this builder
         */
        public Builder exploits(List<Integer> v) {
            exploits = copy(v, "exploits");
            return this;
        }

        /**
         * @param v goal samplings, at least one
         * @return this builder
         */
        public Builder goals(List<GoalSampling> v) {
            goals = copy(v, "goals");
            return this;
        }

        /**
         * @return the grid
         * @throws IllegalArgumentException if a value is out of its range
         */
        public ParameterGrid build() {
            ParameterGrid grid = new ParameterGrid(joints, armLengths, precisions, neighborhoods,
                    errorMargins, endogenousWeights, trains, exploits, goals);
            grid.cells();
            return grid;
        }
    }
}
