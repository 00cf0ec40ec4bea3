package io.github.cnl.experiment;

import java.util.Objects;
import java.util.function.Function;

/**
 * A column appended to every row of a study after its metrics, so that a rows file says how its
 * rows were made without its plan: a setting of the study (the task, the exploitation, the learner
 * options), read back into the row's cell, or a value derived from the cell (the k_N a comparison's
 * method took), checked on reading.
 *
 * @param name the column's name
 * @param setting the setting it writes, or null for a derived value
 * @param text the column's text for a cell (no comma)
 */
public record Provenance(String name, Axis<?> setting, Function<Cell, String> text) {

    /**
     * Checks the name.
     *
     * @param name the column's name: lower case letters, digits and underscores
     * @param setting the setting it writes, or null for a derived value
     * @param text the column's text for a cell
     * @throws IllegalArgumentException if the name is malformed or is not the setting's
     */
    public Provenance {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(text, "text");
        if (!name.matches("[a-z][a-z0-9_]*")) {
            throw new IllegalArgumentException("provenance column must be lower case letters, digits and"
                    + " underscores, got '" + name + "'");
        }
        if (setting != null && !setting.name().equals(name)) {
            throw new IllegalArgumentException("the column of setting " + setting.name() + " must bear its name, got '"
                    + name + "'");
        }
    }

    /**
     * {@return the column writing its value, under its name}
     *
     * @param setting a setting of the study
     * @param <T> its type
     */
    public static <T> Provenance of(Axis<T> setting) {
        return new Provenance(setting.name(), setting, cell -> setting.format(cell.get(setting)));
    }

    /**
     * {@return a column derived from the cell}
     *
     * @param name the column's name
     * @param text the column's text for a cell (no comma)
     */
    public static Provenance derived(String name, Function<Cell, String> text) {
        return new Provenance(name, null, text);
    }

    /**
     * {@return whether it is the same column: of the same setting (whose text the setting gives), or
     *     derived under the same name by the same function}
     *
     * @param o another object
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof Provenance p && name.equals(p.name) && setting == p.setting
                && (setting != null || text.equals(p.text));
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + (setting == null ? text.hashCode() : setting.hashCode());
    }

    /**
     * {@return the column's text for it}
     *
     * @param cell a cell of the study
     * @throws IllegalStateException if the text holds a comma or a line break
     */
    public String textOf(Cell cell) {
        String t = text.apply(cell);
        if (t.indexOf(',') >= 0 || t.indexOf('\n') >= 0) {
            throw new IllegalStateException("provenance column " + name + " must hold no comma, got '" + t + "'");
        }
        return t;
    }
}
