package io.github.cnl.experiment;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.TreeMap;

/**
 * One configuration of a study: a value for every axis of its {@link Schema}, column axes first,
 * then settings. Cells order by their column values, axis by axis in column order, which is the
 * order of the rows in files.
 */
public final class Cell implements Comparable<Cell> {

    private final Schema schema;
    private final List<Object> values;

    /**
     * The cell of the given values, checked by their axes.
     *
     * @param schema the study's schema
     * @param values one value per axis of {@link Schema#axes()}, in that order
     * @throws IllegalArgumentException if a value is missing, of the wrong type or refused by its axis
     */
    public Cell(Schema schema, List<?> values) {
        this.schema = Objects.requireNonNull(schema, "schema");
        List<Axis<?>> axes = schema.axes();
        if (values.size() != axes.size()) {
            throw new IllegalArgumentException("a cell of " + schema.name() + " needs " + axes.size()
                    + " values, got " + values.size());
        }
        List<Object> checked = new ArrayList<>(values.size());
        for (int i = 0; i < axes.size(); i++) {
            checked.add(axes.get(i).check(values.get(i)));
        }
        this.values = List.copyOf(checked);
    }

    /** {@return the schema} */
    public Schema schema() {
        return schema;
    }

    /**
     * {@return this cell's value of it}
     *
     * @param axis an axis of the schema
     * @param <T> its type
     * @throws IllegalArgumentException if the schema has no such axis
     */
    public <T> T get(Axis<T> axis) {
        List<Axis<?>> axes = schema.axes();
        for (int i = 0; i < axes.size(); i++) {
            if (axes.get(i) == axis) {
                return axis.type().cast(values.get(i));
            }
        }
        throw new IllegalArgumentException("study " + schema.name() + " has no axis " + axis.name());
    }

    /**
     * {@return this cell with that value of the axis}
     *
     * @param axis an axis of the schema
     * @param value its new value
     * @param <T> its type
     * @throws IllegalArgumentException if the schema has no such axis or the value is refused
     */
    public <T> Cell with(Axis<T> axis, T value) {
        List<Object> changed = new ArrayList<>(values);
        changed.set(schema.indexOf(axis.name()), value);
        return new Cell(schema, changed);
    }

    /** {@return the values, in the order of {@link Schema#axes()}} */
    public List<Object> values() {
        return values;
    }

    /** {@return the column values' canonical texts, in column order} */
    public List<String> csvFields() {
        List<String> f = new ArrayList<>();
        for (int i = 0; i < schema.columns().size(); i++) {
            f.add(schema.columns().get(i).format(values.get(i)));
        }
        return f;
    }

    /**
     * The text a seed is derived from: {@code name=value} for every seed axis whose value differs
     * from its default, sorted by name, one per line; empty when every seed axis is at its default.
     *
     * @return the canonical text
     */
    public String seedText() {
        TreeMap<String, String> parts = new TreeMap<>();
        List<Axis<?>> axes = schema.axes();
        for (int i = 0; i < axes.size(); i++) {
            Axis<?> a = axes.get(i);
            if (a.seeded() && !a.defaultValue().equals(values.get(i))) {
                parts.put(a.name(), a.format(values.get(i)));
            }
        }
        StringBuilder b = new StringBuilder();
        parts.forEach((k, v) -> b.append(k).append('=').append(v).append('\n'));
        return b.toString();
    }

    /**
     * The first 64 bits of the SHA-256 of {@link #seedText()}, big-endian.
     *
     * @return the hash
     */
    public long seedHash() {
        try {
            byte[] d = MessageDigest.getInstance("SHA-256").digest(seedText().getBytes(StandardCharsets.UTF_8));
            long h = 0;
            for (int i = 0; i < Long.BYTES; i++) {
                h = (h << 8) | (d[i] & 0xFF);
            }
            return h;
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java platform has SHA-256", e);
        }
    }

    /** By column values, axis by axis in column order. */
    @Override
    public int compareTo(Cell other) {
        List<Axis<?>> columns = schema.columns();
        for (int i = 0; i < columns.size(); i++) {
            int c = columns.get(i).compare(values.get(i), other.values.get(i));
            if (c != 0) {
                return c;
            }
        }
        return 0;
    }

    /** Same schema and equal values. */
    @Override
    public boolean equals(Object o) {
        return o instanceof Cell c && c.schema.equals(schema) && c.values.equals(values);
    }

    @Override
    public int hashCode() {
        return values.hashCode();
    }

    /** {@return the columns as {@code joints=3 arm_length=50.0 ...}, for messages} */
    @Override
    public String toString() {
        List<String> fields = csvFields();
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < fields.size(); i++) {
            b.append(i == 0 ? "" : " ").append(schema.columns().get(i).name()).append('=').append(fields.get(i));
        }
        return b.toString();
    }
}
