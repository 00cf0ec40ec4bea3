package io.github.cnl.core.model;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/**
 * A NIST StRD linear regression dataset stored as a test resource: {@code certified NAME VALUE} lines
 * (the certified parameter estimates, intercept first), then data lines {@code y x1 ... xn};
 * {@code #} starts a comment line.
 *
 * @param certified the certified estimates {@code B0, ..., Bn}
 * @param x the regressors, one row per observation
 * @param y the responses
 */
record NistDataset(double[] certified, double[][] x, double[] y) {

    /** Reads the resource {@code name} next to this class. */
    static NistDataset load(String name) {
        List<Double> certified = new ArrayList<>();
        List<double[]> rows = new ArrayList<>();
        try (InputStream in = NistDataset.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalArgumentException("no test resource " + name);
            }
            BufferedReader reader = new BufferedReader(new InputStreamReader(in, StandardCharsets.US_ASCII));
            for (String line = reader.readLine(); line != null; line = reader.readLine()) {
                String text = line.trim();
                if (text.isEmpty() || text.startsWith("#")) {
                    continue;
                }
                String[] fields = text.split("\\s+");
                if (fields[0].equals("certified")) {
                    certified.add(Double.parseDouble(fields[2]));
                } else {
                    double[] row = new double[fields.length];
                    for (int k = 0; k < fields.length; k++) {
                        row[k] = Double.parseDouble(fields[k]);
                    }
                    rows.add(row);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        double[][] x = new double[rows.size()][];
        double[] y = new double[rows.size()];
        for (int k = 0; k < x.length; k++) {
            double[] row = rows.get(k);
            y[k] = row[0];
            x[k] = java.util.Arrays.copyOfRange(row, 1, row.length);
        }
        return new NistDataset(certified.stream().mapToDouble(Double::doubleValue).toArray(), x, y);
    }
}
