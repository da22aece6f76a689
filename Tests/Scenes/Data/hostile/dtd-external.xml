<!-- expect: a DTD -->
<!DOCTYPE scene SYSTEM "file:///etc/passwd">
<scene version="3.0.0"/>
