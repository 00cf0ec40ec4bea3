package io.github.cnl.experiment;

/** Field parsing shared by the CSV readers, with messages that name the column. */
final class Csv {

    private Csv() {
    }

    static int parseInt(String[] fields, int index, String column) {
        try {
            return Integer.parseInt(fields[index]);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(column + " must be an integer, got '" + fields[index] + "'");
        }
    }

    static long parseLong(String[] fields, int index, String column) {
        try {
            return Long.parseLong(fields[index]);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(column + " must be an integer, got '" + fields[index] + "'");
        }
    }

    static double parseDouble(String[] fields, int index, String column) {
        String field = fields[index];
        if (field.isEmpty() || !field.equals(field.strip())
                || "dDfF".indexOf(field.charAt(field.length() - 1)) >= 0) {
            // Double.parseDouble would accept " 1", "1d" or "2f"; the files hold Double.toString output only.
            throw new IllegalArgumentException(column + " must be a number, got '" + field + "'");
        }
        try {
            return Double.parseDouble(field);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(column + " must be a number, got '" + field + "'");
        }
    }
}
