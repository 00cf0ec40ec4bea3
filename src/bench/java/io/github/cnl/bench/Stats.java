package io.github.cnl.bench;

import java.util.Locale;

/** Mean and standard error of a few values, formatted in percent. */
public final class Stats {

    private Stats() {
    }

    public static double mean(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s / v.length;
    }

    public static double standardError(double[] v) {
        if (v.length < 2) {
            return 0;
        }
        double m = mean(v);
        double s = 0;
        for (double x : v) {
            s += (x - m) * (x - m);
        }
        return Math.sqrt(s / (v.length - 1) / v.length);
    }

    /** @return "mean ± se" of fractions, in percent with three decimals */
    public static String percent(double[] v) {
        return String.format(Locale.ROOT, "%.3f ± %.3f", 100 * mean(v), 100 * standardError(v));
    }

    public static int[] ints(String list) {
        String[] parts = list.split(",");
        int[] v = new int[parts.length];
        for (int i = 0; i < parts.length; i++) {
            v[i] = Integer.parseInt(parts[i].trim());
        }
        return v;
    }

    public static double[] doubles(String list) {
        String[] parts = list.split(",");
        double[] v = new double[parts.length];
        for (int i = 0; i < parts.length; i++) {
            v[i] = Double.parseDouble(parts[i].trim());
        }
        return v;
    }
}
