package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeSet;

/**
 * The values a study crosses: a list of values per column axis, whose Cartesian product is the
 * grid's cells, and one value per setting. Built with {@link #builder(Schema)}; an axis not given
 * takes its default as its only value. Lists are kept sorted in file order and without repeats, so
 * that two grids of the same values are equal whatever the order they were given in.
 */
public final class Grid {

    /** The most cells a grid may hold: a guard against mistyped lists. */
    public static final int MAX_CELLS = 1_000_000;

    private final Schema schema;
    private final Map<Axis<?>, List<Object>> values;
    private List<Cell> cells;

    private Grid(Schema schema, Map<Axis<?>, List<Object>> values) {
        this.schema = schema;
        this.values = values;
    }

    /**
     * {@return a builder whose every axis holds its default}
     *
     * @param schema the study's schema
     */
    public static Builder builder(Schema schema) {
        return new Builder(schema);
    }

    /** {@return the schema} */
    public Schema schema() {
        return schema;
    }

    /**
     * {@return its values, sorted}
     *
     * @param axis an axis of the schema
     */
    public List<Object> values(Axis<?> axis) {
        List<Object> v = values.get(axis);
        if (v == null) {
            throw new IllegalArgumentException("study " + schema.name() + " has no axis " + axis.name());
        }
        return v;
    }

    /**
     * {@return its values' canonical texts, comma-separated, in file order}
     *
     * @param axis an axis of the schema
     */
    public String text(Axis<?> axis) {
        List<String> parts = new ArrayList<>();
        for (Object v : values(axis)) {
            parts.add(axis.format(v));
        }
        return String.join(",", parts);
    }

    /**
     * {@return the cells of the study that the cells of the product of the values stand for
     *     ({@link Schema#canonical()}), sorted}
     */
    public synchronized List<Cell> cells() {
        if (cells == null) {
            cells = product();
        }
        return cells;
    }

    private List<Cell> product() {
        List<List<Object>> partial = new ArrayList<>();
        partial.add(List.of());
        for (Axis<?> axis : schema.axes()) {
            List<List<Object>> next = new ArrayList<>();
            for (List<Object> prefix : partial) {
                for (Object v : values.get(axis)) {
                    List<Object> longer = new ArrayList<>(prefix);
                    longer.add(v);
                    next.add(longer);
                }
            }
            partial = next;
        }
        TreeSet<Cell> cells = new TreeSet<>();
        for (List<Object> v : partial) {
            Cell cell = schema.canonical().apply(new Cell(schema, v));
            if (cell != null) {
                cells.add(cell);
            }
        }
        return List.copyOf(cells);
    }

    /**
     * {@return whether it is one of {@link #cells()}}
     *
     * @param cell a cell of the schema
     */
    public boolean contains(Cell cell) {
        if (!cell.schema().equals(schema)) {
            return false;
        }
        List<Cell> all = cells();
        int i = Collections.binarySearch(all, cell);
        return i >= 0 && all.get(i).equals(cell);
    }

    /** Same schema and the same values on every axis. */
    @Override
    public boolean equals(Object o) {
        return o instanceof Grid g && g.schema.equals(schema) && g.values.equals(values);
    }

    @Override
    public int hashCode() {
        return values.hashCode();
    }

    /** Builds a {@link Grid}; every setter checks its values at once. */
    public static final class Builder {
        private final Schema schema;
        private final Map<Axis<?>, List<Object>> values = new LinkedHashMap<>();

        private Builder(Schema schema) {
            this.schema = Objects.requireNonNull(schema, "schema");
            for (Axis<?> a : schema.axes()) {
                values.put(a, List.of(a.defaultValue()));
            }
        }

        /**
         * {@return this builder}
         *
         * @param axis an axis of the schema
         * @param list its values, at least one (one only for a setting), each accepted by the axis
         * @param <T> the axis's type
         * @throws IllegalArgumentException if the schema has no such axis, the list is empty, a
         *         setting gets several values or a value is refused
         */
        public <T> Builder values(Axis<T> axis, List<? extends T> list) {
            if (!values.containsKey(axis)) {
                throw new IllegalArgumentException("study " + schema.name() + " has no axis " + axis.name());
            }
            if (list.isEmpty()) {
                throw new IllegalArgumentException(axis.name() + " must hold at least one value");
            }
            TreeSet<Object> sorted = new TreeSet<>(axis::compare);
            for (T v : list) {
                sorted.add(axis.check(v));
            }
            if (schema.settings().contains(axis) && sorted.size() > 1) {
                throw new IllegalArgumentException(axis.option() + " takes one value, got " + list.size());
            }
            values.put(axis, List.copyOf(sorted));
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param axis an axis of the schema
         * @param value its only value
         * @param <T> the axis's type
         * @throws IllegalArgumentException if the schema has no such axis or the value is refused
         */
        public <T> Builder value(Axis<T> axis, T value) {
            return values(axis, List.of(value));
        }

        /**
         * Reads an option's text for an axis ({@link Axis#parseList}).
         *
         * @param axis an axis of the schema
         * @param text the option's text
         * @param <T> the axis's type
         * @return this builder
         * @throws IllegalArgumentException if the text is malformed or a value refused
         */
        public <T> Builder parse(Axis<T> axis, String text) {
            return values(axis, axis.parseList(text));
        }

        /**
         * {@return the grid}
         *
         * @throws IllegalArgumentException if it would hold more than {@link #MAX_CELLS} cells
         */
        public Grid build() {
            double size = 1;
            for (List<Object> v : values.values()) {
                size *= v.size();
            }
            if (size > MAX_CELLS) {
                throw new IllegalArgumentException("a grid may hold at most " + MAX_CELLS + " cells, got "
                        + (long) size);
            }
            return new Grid(schema, new LinkedHashMap<>(values));
        }
    }
}
