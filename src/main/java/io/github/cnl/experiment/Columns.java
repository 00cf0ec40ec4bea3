package io.github.cnl.experiment;

import java.math.BigDecimal;
import java.math.MathContext;

/** Human words for the columns of episodes.csv: axis labels and legend entries. */
public final class Columns {

    private Columns() {
    }

    /**
     * {@return an axis label with its unit, or the name itself for an unknown column}
     *
     * @param column a column name
     */
    public static String axisLabel(String column) {
        return switch (column) {
            case "joints" -> "number of joints";
            case "arm_length" -> "arm length L";
            case "precision" -> "precision range \u03c1 (fraction of each perception's range)";
            case "neighborhood" -> "neighbourhood multiplier k_N";
            case "error_margin" -> "error margin \u03b5";
            case "endogenous_weight" -> "endogenous weight w_endo";
            case "train" -> "learning cycles";
            case "exploit" -> "exploitation cycles";
            case "mean_error" -> "mean goal error (% of the reach diameter 2L)";
            case "median_error" -> "median goal error (% of the reach diameter 2L)";
            case "std_error" -> "std of goal error (% of the reach diameter 2L)";
            case "contexts" -> "contexts at the end of learning";
            case "endogenous_kept" -> "endogenous learning situations kept (per episode)";
            case "endogenous_proposed" -> "endogenous learning situations proposed (per episode)";
            case "mean_neighborhood" -> "mean neighbourhood size (contexts)";
            case "learning_s" -> "learning time (s)";
            case "exploitation_s" -> "exploitation time (s)";
            default -> column;
        };
    }

    /**
     * {@return the factor that turns the column's values into its axis unit: 100 for goal errors
     *     (fractions shown in percent), 1 otherwise}
     *
     * @param column a column name
     */
    public static double scale(String column) {
        return column.endsWith("_error") ? 100 : 1;
    }

    /**
     * {@return a legend phrase such as "6 joints" or "\u03c1 = 3 %"}
     *
     * @param column a parameter column
     * @param value its value in a cell: a Double, or a String for word columns
     */
    public static String describe(String column, Object value) {
        if (!(value instanceof Double d)) {
            return "goals".equals(column) ? "goals: " + value : column + " = " + value;
        }
        return switch (column) {
            case "joints" -> number(d) + (d == 1 ? " joint" : " joints");
            case "arm_length" -> "L = " + number(d);
            case "precision" -> "\u03c1 = " + number(d * 100) + " %";
            case "neighborhood" -> "k_N = " + number(d);
            case "error_margin" -> "\u03b5 = " + number(d);
            case "endogenous_weight" -> "w_endo = " + number(d);
            case "train" -> number(d) + " learning cycles";
            case "exploit" -> number(d) + " exploitation cycles";
            default -> column + " = " + number(d);
        };
    }

    /**
     * {@return it with at most 6 significant digits and no trailing zeros ("3", "0.1", "2.5E-7")}
     *
     * @param value a number
     */
    public static String number(double value) {
        if (!Double.isFinite(value)) {
            return Double.toString(value);
        }
        if (value == Math.rint(value) && Math.abs(value) < 1e15) {
            return Long.toString((long) value);
        }
        return new BigDecimal(value).round(new MathContext(6)).stripTrailingZeros().toString();
    }
}
