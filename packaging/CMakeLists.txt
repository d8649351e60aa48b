# Packaging is completed in packaging/ (CPack DEB, desktop file, AppStream metainfo).
